// `layers`: the paper's Fig. 8 in miniature. A block of three stacked slabs standing on the
// floor of a periodic channel, each slab its own layer id and activation energy, the middle one
// weakest, under a governed current; the weak layer must recede fastest (the notch that becomes
// the paper's arch).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/calibrate/stirred_tank.h"
#include "src/common/csv_file.h"
#include "src/validation/dissolution_checks.h"
#include "src/validation/validation.h"

namespace strata {

namespace {
constexpr float kSlab = 0.5f;  // slab thickness, units of L: the block is 1 x 1 x 1.5 L
constexpr int kLayers = 3;
/// Bottom, middle, top: the middle slab needs half the others' energy (m^2/s).
constexpr float kLayerActivation[kLayers] = {0.2f, 0.05f, 0.2f};
constexpr double kStopFraction = 0.15;  // of the whole block: a notch, not a ruin
}  // namespace

ValidationResult RunLayers(const ValidationOptions& options) {
    const int res = SceneResolution(options, "layers");
    TankSetup tank;
    tank.resolution = res;
    tank.stirring = Stirring::Current;
    tank.size = {3.0f, 2.5f, 2.5f};
    tank.backend = options.backend;
    RockSpec rock;
    rock.centre = {0.5f * tank.size.x, 0.5f * tank.size.y, 0.0f};  // on the floor
    rock.radius = kLayers * kSlab;
    rock.activation.assign(kLayerActivation, kLayerActivation + kLayers);
    rock.layerAt = [](Vec3 u) {
        if (std::max(std::fabs(u.x), std::fabs(u.y)) > 0.5f || u.z < 0.0f) return -1;
        const int layer = int(u.z / kSlab);
        return layer < kLayers ? layer : -1;
    };
    const DissolutionRun run = DissolveTank(BuildTank(tank, rock), {kStopFraction, 10.0});

    int total[kLayers] = {};
    double gone[kLayers] = {};  // particles' worth of volume, partly dissolved ones included
    for (size_t i = 0; i < run.RockCount(); ++i) {
        total[run.rockLayer[i]] += 1;
        gone[run.rockLayer[i]] += run.goneFraction[i];
    }
    // Recession: dissolved volume over the slab's upstream face (1 L wide, kSlab high), the
    // depth of the notch were it eaten from the front.
    const double cell = double(run.soluteSpacing) * run.soluteSpacing * run.soluteSpacing;
    const double face = double(kRockLength) * kSlab * kRockLength;
    double recession[kLayers];
    for (int k = 0; k < kLayers; ++k) recession[k] = gone[k] * cell / face;
    const double strongest = std::max(recession[0], recession[2]);
    const double ratio = strongest > 0.0 ? recession[1] / strongest : (recession[1] > 0 ? 1e9 : 0);

    ValidationResult r;
    r.name = "layers";
    std::ostringstream t;
    t.precision(4);
    t << "layers: 1 x 1 x 1.5 L block (L = " << kRockLength
      << " m) of three slabs on the floor of a periodic channel, current 0.5 m/s, L/d = " << res
      << ", run until " << 100 * kStopFraction << " % of the block dissolved, device "
      << DeviceDescription(options.backend) << "\n";
    t << "  layer   E0_m2/s2  particles  dissolved_fraction  recession_mm\n";
    const char* names[kLayers] = {"bottom", "middle", "top   "};
    for (int k = 0; k < kLayers; ++k)
        t << "  " << names[k] << "  " << kLayerActivation[k] << "  " << total[k] << "  "
          << gone[k] / std::max(total[k], 1) << "  " << 1000.0 * recession[k] << "\n";
    t << "  " << run.Describe() << "\n";
    r.table = t.str();
    r.metric = "weak_to_strong_recession";
    r.value = ratio;
    r.target = ">1";
    r.pass = ratio > 1.0;
    if (!options.csvPath.empty()) {
        std::vector<std::vector<double>> rows;
        for (int s = 0; s <= 100; ++s) {
            const double time = run.endTime * s / 100.0;
            std::vector<double> row = {time, 0, 0, 0};
            for (size_t i = 0; i < run.RockCount(); ++i)
                if (run.dissolvedAt[i] >= 0.0f && run.dissolvedAt[i] <= time)
                    row[1 + run.rockLayer[i]] += 1.0 / total[run.rockLayer[i]];
            rows.push_back(row);
        }
        WriteCsv(options.csvPath, "t,fraction_bottom,fraction_middle,fraction_top", rows);
    }
    return r;
}

}  // namespace strata

// Ensemble statistics of dissolution runs, on hand-made runs whose answers are known.
#include "src/calibrate/ensemble.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace strata {
namespace {

bool SameBits(const Vec4& a, const Vec4& b) { return std::memcmp(&a, &b, sizeof(Vec4)) == 0; }

/// A run of `count` particles dissolving at the given times (the rest never), ending at `end`,
/// recorded every kStep as a simulation records every step.
constexpr double kStep = 1e-3;
DissolutionRun MadeRun(size_t count, std::vector<double> times, double end) {
    DissolutionRun run;
    run.rockPos.assign(count, Vec3{});
    run.rockLayer.assign(count, 0);
    run.dissolvedAt.assign(count, -1.0f);
    for (size_t i = 0; i < times.size(); ++i) run.dissolvedAt[i] = float(times[i]);
    const long steps = std::lround(end / kStep);
    for (long k = 0; k <= steps; ++k) {
        const double t = double(k) * kStep;
        size_t gone = 0;
        for (double ti : times) gone += ti <= t + 1e-12;
        run.Record(t, double(gone) / double(count));
    }
    run.endTime = end;
    return run;
}

TEST(Ensemble, EstimateIsTheMeanAndItsStandardError) {
    const Estimate e = EstimateOf({1.0, 2.0, 3.0, 4.0});
    EXPECT_DOUBLE_EQ(e.mean, 2.5);
    // sample variance 5/3, standard error sqrt(5/3 / 4)
    EXPECT_NEAR(e.standardError, std::sqrt(5.0 / 12.0), 1e-12);
    EXPECT_TRUE(std::isnan(EstimateOf({7.0}).standardError));
    EXPECT_TRUE(std::isnan(EstimateOf({}).mean));
}

TEST(Ensemble, MeanFractionTimesAndSpread) {
    const DissolutionRun a = MadeRun(4, {0.1, 0.2, 0.3, 0.4}, 1.0);
    const DissolutionRun b = MadeRun(4, {0.3, 0.4, 0.5, 0.6}, 0.8);
    const Ensemble e({&a, &b});
    EXPECT_DOUBLE_EQ(e.EndTime(), 0.8);
    EXPECT_DOUBLE_EQ(e.FractionAt(0.35).mean, (0.75 + 0.25) / 2);
    EXPECT_NEAR(e.TimeToFraction(0.5).mean, (0.2 + 0.4) / 2, 1e-9);
    EXPECT_NEAR(e.TimeToFraction(0.5).standardError, 0.1, 1e-9);  // |0.2 - 0.4| / 2
    // Each particle's volume goes within the step that ends at its time: its midpoint counts.
    EXPECT_NEAR(e.MeanTimeOfFirst(0.5).mean, (0.15 + 0.35) / 2 - 0.5 * kStep, 1e-9);
    EXPECT_DOUBLE_EQ(e.RealizationSpread(), 0.5);  // b trails a by two particles of four
    EXPECT_EQ(e.StepTimes().size(), 801u);         // the record's times up to the end, 0.8
}

TEST(Ensemble, LargestMeanDifferenceIsFoundAtAStep) {
    const DissolutionRun a1 = MadeRun(2, {0.1, 0.2}, 1.0), a2 = MadeRun(2, {0.1, 0.4}, 1.0);
    const DissolutionRun b1 = MadeRun(2, {0.3, 0.5}, 1.0), b2 = MadeRun(2, {0.3, 0.5}, 1.0);
    const EnsembleDifference d =
        MaxMeanFractionDifference(Ensemble({&a1, &a2}), Ensemble({&b1, &b2}));
    // On [0.2, 0.3) a's mean is 0.75 and b's 0: the gap opens at t = 0.2.
    EXPECT_DOUBLE_EQ(d.value, 0.75);
    EXPECT_DOUBLE_EQ(d.time, 0.2);
    EXPECT_DOUBLE_EQ(d.standardError, 0.25);  // a: fractions 1 and 0.5; b: no spread
}

TEST(Ensemble, RealizationsPerturbTheStartBySeedOnly) {
    auto start = [](int realization) {
        TankSetup tank;
        tank.resolution = 4;
        tank.realization = realization;
        RockSpec rock;
        rock.layerAt = [](Vec3 u) { return InsideRockShape(RockShape::Cube, u) ? 0 : -1; };
        rock.activation = {1e-4f};
        rock.centre = 0.5f * tank.size;
        return BuildTank(tank, rock);
    };
    const TankScene a = start(1), again = start(1), b = start(2), lattice = start(0);
    ASSERT_EQ(a.particles.size(), b.particles.size());
    size_t same = 0, moved = 0;
    for (size_t i = 0; i < a.particles.size(); ++i) {
        same += SameBits(a.particles.pos[i], again.particles.pos[i]);
        moved += !SameBits(a.particles.pos[i], b.particles.pos[i]);
    }
    EXPECT_EQ(same, a.particles.size());  // a seed gives the same bits
    EXPECT_GT(moved, a.fluidCount / 2);   // another seed, another flow
    // The rock is the same in every realization: only the water's start differs.
    for (size_t i = 0; i < a.rockCount; ++i)
        EXPECT_TRUE(SameBits(a.particles.pos[i], lattice.particles.pos[i])) << i;
}

TEST(Ensemble, NeedsARun) { EXPECT_ANY_THROW(Ensemble({})); }

// A ShapeRuns runs a case once and hands the same run back; another ShapeRuns runs it afresh,
// to the same bits (runs are deterministic); a realization is a case of its own.
TEST(ShapeRuns, RecallsACaseAndRunsItAgainElsewhereToTheSameBits) {
    ShapeCase c;
    c.shape = RockShape::Cube;
    c.activation = 0.05f;
    c.resolution = 4;
    c.stirring = Stirring::Rotating;
    ShapeRuns runs, others;
    const DissolutionRun& first = runs.Run(c);
    EXPECT_EQ(&runs.Run(c), &first);
    const DissolutionRun& fresh = others.Run(c);
    EXPECT_NE(&fresh, &first);
    EXPECT_EQ(fresh.dissolvedAt, first.dissolvedAt);
    EXPECT_EQ(fresh.seriesFraction, first.seriesFraction);
    ShapeCase another = c;
    another.realization = 1;
    EXPECT_NE(&runs.Run(another), &first);
    EXPECT_EQ(SimulateEnsemble(runs, c, 2).size(), 2u);
}

}  // namespace
}  // namespace strata

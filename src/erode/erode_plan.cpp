#include "src/erode/erode_plan.h"

#include <filesystem>
#include <sstream>

#include "src/params/preset_io.h"

namespace strata {

namespace {

bool OverridesKey(const std::vector<std::string>& overrides, std::string_view key) {
    for (const std::string& kv : overrides) {
        const size_t eq = kv.find('=');
        std::string_view k(kv.data(), eq == std::string::npos ? kv.size() : eq);
        while (!k.empty() && k.back() == ' ') k.remove_suffix(1);
        while (!k.empty() && k.front() == ' ') k.remove_prefix(1);
        if (k == key) return true;
    }
    return false;
}

bool IsBuiltinPreset(const std::string& preset) {
    if (preset.find('/') != std::string::npos || preset.ends_with(".toml") ||
        std::filesystem::exists(preset))
        return false;
    for (const std::string& name : BuiltinPresetNames())
        if (name == preset) return true;
    return false;
}

}  // namespace

void UseAutoSpacingOnInput(SceneConfig& config, const std::string& preset,
                           const std::vector<std::string>& overrides, bool hasInput) {
    if (hasInput && IsBuiltinPreset(preset) && !OverridesKey(overrides, "sim.spacing"))
        config.sim.spacing = 0.0;
}

std::string ErodePlan::Text() const {
    std::ostringstream s;
    const ScenePlan& p = choice.plan;
    s << choice.why << "\n";
    s << "plan: " << DescribePlan(p, limits.backend);
    if (limits.backend == Backend::Cpu) {
        const int threads = CpuThreadCount();
        s.precision(2);
        s << "; expected ~" << p.CpuSeconds(threads) / 60.0 << " min on " << threads
          << " CPU threads (" << kCpuCoreSecondsPerParticleStep * 1e6
          << " us per particle-step per core, measured)";
    } else {
        s << "; GPU time per particle-step not measured yet: no expected time";
    }
    return s.str();
}

ErodePlan PlanErode(SceneConfig& config, const Heightfield& terrain, Backend backend,
                    size_t maxMemory) {
    ErodePlan plan;
    plan.limits = LimitsFor(config, backend, maxMemory);
    const TerrainProfile profile = ProfileTerrain(terrain, config.input.heightOffset);
    plan.choice = ChooseSpacing(config, profile, plan.limits);
    config.sim.spacing = plan.choice.spacing;
    config.sim.soluteSpacing = plan.choice.soluteSpacing;
    return plan;
}

}  // namespace strata

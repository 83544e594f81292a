// The terminal progress bar, and its log-line form for a stderr that is not a terminal.
#include "src/cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace strata::cli {

std::string ProgressText(const ProgressInfo& info, double elapsed) {
    char text[160];
    int n = std::snprintf(text, sizeof text, "%3.0f%%", 100.0 * info.fraction);
    auto append = [&](auto... args) {
        if (n >= 0 && n < int(sizeof text)) n += std::snprintf(text + n, sizeof text - n, args...);
    };
    if (info.simDuration > 0)
        append("  t=%.1f/%.1f s  %.0f steps/s", info.simTime, info.simDuration,
               elapsed > 0 ? info.steps / elapsed : 0.0);
    if (info.fraction > 0.01 && info.fraction < 1.0) {
        const int eta = int(elapsed * (1.0 - info.fraction) / info.fraction);
        append("  ETA %d:%02d", eta / 60, eta % 60);
    }
    return text;
}

ProgressBar::ProgressBar(bool quiet)
    : quiet_(quiet),
      terminal_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

ProgressBar::~ProgressBar() { Finish(); }

bool ProgressBar::Update(const ProgressInfo& info) {
    if (quiet_) return true;
    const auto now = std::chrono::steady_clock::now();
    if (info.phase != phase_) {
        if (drawn_) std::fputc('\n', stderr);
        drawn_ = false;
        phase_ = info.phase;
        start_ = lastDraw_ = now;
        if (!terminal_) std::fprintf(stderr, "strata: %s\n", info.phase.c_str());
    }
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (!terminal_) {
        if (std::chrono::duration<double>(now - lastDraw_).count() < kLogLineInterval) return true;
        lastDraw_ = now;
        std::fprintf(stderr, "strata: %s %s\n", info.phase.c_str(),
                     ProgressText(info, elapsed).c_str());
        return true;
    }
    if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(200) && info.fraction < 1.0)
        return true;
    lastDraw_ = now;
    const int width = 30;
    const int filled = int(info.fraction * width + 0.5);
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '-';
    bar[width] = 0;
    std::fprintf(stderr, "\r%-10s [%s] %s   ", info.phase.c_str(), bar,
                 ProgressText(info, elapsed).c_str());
    std::fflush(stderr);
    drawn_ = true;
    return true;
}

void ProgressBar::Finish() {
    if (drawn_ && terminal_ && !quiet_) std::fputc('\n', stderr);
    drawn_ = false;
}

}  // namespace strata::cli

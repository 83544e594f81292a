# sweep_plot.gp: strata_sweep's speed-against-error plot. One panel per scene, error against wall
# time per run (log-log); colour = pressure solver, symbol and dash = CFL number, a line through
# the spacings of one solver and CFL, each point labelled with its spacing (dam break: L/d).
# Presets: heightmap RMSE against the scene's reference run (the finest, black star); runs whose
# heightmap equals the reference's (RMSE 0, e.g. where the 5 ms step cap hides the CFL number)
# sit on the dashed "0" line with open symbols. Dam break: surge-front error against Martin &
# Moyce (1952), with the validation's 10 % target.
#
# strata_sweep runs it as
#   gnuplot -e "csv='DIR/sweep.csv'; png='DIR/sweep.png'; scenes='coastal-arch river-bed \
#     dam-break'; solvers='wcsph'; cfls='0.4 0.2'; device='CPU (2 OpenMP threads)'" sweep_plot.gp
# and by hand, in a sweep's directory, `gnuplot /path/to/bench/sweep_plot.gp` uses the defaults.

if (!exists("csv")) csv = "sweep.csv"
if (!exists("png")) png = "sweep.png"
if (!exists("scenes")) scenes = "coastal-arch river-bed dam-break"
if (!exists("solvers")) solvers = "wcsph"
if (!exists("cfls")) cfls = "0.4 0.1"
if (!exists("device")) device = ""

set datafile separator comma
set datafile columnheaders
n = words(scenes)
ns = words(solvers)
nc = words(cfls)
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size 600 * n, 540 font ",10" linewidth 1.5
} else {
    set terminal png size 600 * n, 540
}
set output png

colour(s) = word("#1f77b4 #d62728 #2ca02c #9467bd #ff7f0e", (s - 1) % 5 + 1)
filled(c) = word("7 5 9 11 13", (c - 1) % 5 + 1) + 0
open(c) = filled(c) - 1
# Rows of one solver and CFL that ran, in the panel's scene (sc).
sel(s, c) = strcol("scene") eq sc && strcol("solver") eq word(solvers, s) && \
            abs(column("cfl") - real(word(cfls, c))) < 1e-9 && column("ok") == 1
isref(x) = column("reference") == 1
# The panel's error of a row; NaN for the presets' reference (its error is 0 by definition).
err(x) = dam ? column("front_max_rel_error") : (isref(0) ? NaN : column("height_rmse_m"))
# Zero errors are drawn on the floor line.
shown(e) = e > 0 ? e : (e == 0 ? floor : NaN)
label(x) = dam ? sprintf("L/d %d", column("resolution")) : sprintf("%g m", column("spacing_m"))

set multiplot layout 1, n title sprintf("strata: error against wall time%s", \
    device eq "" ? "" : " on " . device) font ",12"
set logscale xy
set grid xtics ytics mxtics mytics lc rgb "#e0e0e0", lc rgb "#f0f0f0"
set key top right box opaque font ",9" samplen 3
set xlabel "wall time of the run (s)"
set format x "%g"
set format y "%g"
set offsets graph 0.08, graph 0.25, graph 0.15, graph 0.15

do for [i = 1:n] {
    sc = word(scenes, i)
    dam = sc eq "dam-break"
    set title sc font ",11"
    set ylabel (dam ? "surge front error against experiment (max rel.)" \
                    : "heightmap RMSE against the reference run (m)")
    # Floor for zero errors: a third of the smallest positive error shown.
    stats csv using (strcol("scene") eq sc && column("ok") == 1 && err(0) > 0 ? err(0) : NaN) \
        name "E" nooutput
    floor = exists("E_min") ? E_min / 3.0 : 1e-3
    undefine E_*
    unset label
    unset arrow
    if (dam) {
        set arrow 1 from graph 0, first 0.10 to graph 1, first 0.10 nohead lc rgb "#808080" dt 2
    } else {
        set arrow 1 from graph 0, first floor to graph 1, first floor nohead lc rgb "#a0a0a0" dt 3
        set label 1 "RMSE 0 (heightmap = reference's)" at graph 0.98, first floor right \
            offset 0, char -0.8 font ",8" tc rgb "#606060"
    }
    plot \
        for [s = 1:ns] for [c = 1:nc] csv \
            using (sel(s, c) && err(0) > 0 ? column("wall_s") : NaN):(err(0)) \
            smooth unique with linespoints lc rgb colour(s) dt c pt filled(c) ps 1.3 \
            title sprintf("%s, CFL %s", word(solvers, s), word(cfls, c)), \
        for [s = 1:ns] for [c = 1:nc] csv \
            using (sel(s, c) && err(0) == 0 ? column("wall_s") : NaN):(shown(err(0))) \
            with points lc rgb colour(s) pt open(c) ps 1.5 notitle, \
        for [s = 1:ns] for [c = 1:nc] csv \
            using (sel(s, c) && (dam || !isref(0)) ? column("wall_s") : NaN):(shown(err(0))):(label(0)) \
            with labels offset char 0.8, char 0.7 left font ",8" tc rgb colour(s) notitle, \
        csv using (strcol("scene") eq sc && column("ok") == 1 && isref(0) ? column("wall_s") : NaN) \
            :(dam ? err(0) : floor) with points lc rgb "black" pt 3 ps 2.2 lw 2 \
            title "reference run", \
        NaN with lines lc rgb "#808080" dt 2 title (dam ? "validation target 10 %" : "")
}
unset multiplot
unset output

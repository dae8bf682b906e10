# Error against render time for one scene and budget, the paper's Fig. 4 (b):
# one curve per method, the mean over seeds as a line with points, the
# seeds' min-max spread as a band around it; log-log axes.
#
# Called by make_plots.sh with -e, setting:
#   files    data files (summarize.sh's plots/data/*.dat), space-separated
#   labels   one legend word per file
#   colours  one "#rrggbb" per file
#   metric   "rmse" or "relmse"
#   title    the plot's title
#   out      the PNG to write
#   refnoise the reference's own estimated RMSE (0: not drawn); RMSE only
#
# Columns of a data file: iteration mean_seconds mean_rmse min_rmse max_rmse
# mean_relmse min_relmse max_relmse seeds.

set terminal pngcairo size 900,600 font "DejaVu Sans,11" noenhanced
set output out
set title title
set logscale xy
set format x "%g"
set format y "%g"
set xlabel "render seconds"
set ylabel (metric eq "rmse" ? "RMSE against the reference" : "relMSE against the reference (eps 0.01)")
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set key top right box opaque
set style fill transparent solid 0.18 noborder

mean_col = (metric eq "rmse") ? 3 : 6
lo_col = mean_col + 1
hi_col = mean_col + 2
n = words(files)

plot for [i = 1:n] word(files, i) using 2:(column(lo_col)):(column(hi_col)) \
       with filledcurves lc rgb word(colours, i) notitle, \
     for [i = 1:n] word(files, i) using 2:(column(mean_col)) \
       with linespoints lw 2 pt 7 ps 0.8 lc rgb word(colours, i) title word(labels, i), \
     (metric eq "rmse" && refnoise > 0 ? refnoise : 1/0) with lines dt 2 lw 1.5 lc rgb "#555555" \
       title sprintf("reference noise ~%.3g", refnoise)

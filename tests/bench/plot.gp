# tests/bench/plot.gp - accuracy_vs_time.png from results.csv (report.py runs it):
#   gnuplot -e "csv='OUTDIR/results.csv'; png='accuracy_vs_time.png'" tests/bench/plot.gp
# One curve per knob: wall time (median) against RMSE vs the converged reference.
set terminal pngcairo size 1200,800 font 'Sans,10'
set output png
set datafile separator ','
set datafile columnheaders
set termoption noenhanced
set title "What accuracy costs: error vs time (median whole-process wall time, 1 thread)\nsolid: scanray, dashed: POV-Ray 3.7 +WT1; labels: knob value"
set logscale x
set xlabel 'wall time per render, seconds (log)'
set ylabel 'PSNR vs the converged reference, dB (20 log10(255 / RMSE))'
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set key outside below maxrows 7 font ',9'
knobs = 'grid blur_samples full_grid adaptive size area_illumination math'
k(i) = word(knobs, i)
at(i, col) = strcol('section') eq 'sweep' && strcol('knob') eq k(i) ? column(col) : NaN
plot for [i=1:7] csv using (at(i, 'sr_wall_med')):(column('sr_psnr')) \
         with linespoints lt i lw 2 pt 7 title 'scanray: '.k(i), \
     for [i=1:7] csv using (at(i, 'sr_wall_med')):(column('sr_psnr')):(strcol('value')) \
         with labels offset char 0.6,0.7 font ',8' tc lt i notitle, \
     for [i=1:6] csv using (at(i, 'pov_wall_med')):(column('pov_psnr')) \
         with linespoints lt i lw 1.5 dt 2 pt 6 title 'POV-Ray: '.k(i)

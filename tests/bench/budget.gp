# tests/bench/budget.gp - budget_vs_psnr.png from budget.csv (budget.py runs it):
#   gnuplot -e "csv='OUTDIR/budget.csv'; png='budget_vs_psnr.png'" tests/bench/budget.gp
# Per seed scene: PSNR of the plan's choice at each --budget-rays (solid) and
# of the best fixed setting whose worst case fits the same budget (dashed).
set terminal pngcairo size 1200,800 font 'Sans,10'
set output png
set datafile separator ','
set datafile columnheaders
set termoption noenhanced
set title "Accuracy as a function of the ray budget (--budget-rays, rays a frame)\nsolid: the plan's choice; dashed: the best fixed setting whose worst case fits"
set logscale x
set format x '1e%L'
set xlabel 'ray budget per frame (log)'
set ylabel 'PSNR vs the converged reference, dB'
set grid xtics ytics mxtics mytics lc rgb '#dddddd'
set key bottom right
scenes = 'soft_16x16 dof_near reflect'
s(i) = word(scenes, i)
at(i, col) = strcol('kind') eq 'budget' && strcol('scene') eq s(i) ? column(col) : NaN
plot for [i=1:3] csv using (at(i, 'budget')):(column('psnr')) with linespoints lt i lw 2 pt 7 title s(i).': budget plan', \
     for [i=1:3] csv using (at(i, 'budget')):(column('best_fixed_psnr')) with linespoints lt i lw 1.5 dt 2 pt 6 title s(i).': best fixed'

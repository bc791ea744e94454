# tests/bench/bench.mk - included by the top-level Makefile (host builds);
# uses CLI, PSNR and O from it. tests/bench/README.md says what each step does.
#   make bench        the full sweep; rewrites tests/bench/REPORT.md and accuracy_vs_time.png
#   make bench-quick  about a minute (CI): small images, 3 runs, sanity checks on
#                     the numbers; writes only $(O)/bench-quick/
.PHONY: bench bench-quick
bench: $(CLI) $(PSNR)
	tests/bench/run.sh --build-root $(O) $(CLI) $(PSNR) $(O)/bench
bench-quick: $(CLI) $(PSNR)
	tests/bench/run.sh --quick --build-root $(O) $(CLI) $(PSNR) $(O)/bench-quick

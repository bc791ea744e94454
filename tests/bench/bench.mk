# tests/bench/bench.mk - included by the top-level Makefile (host builds).
# Uses CLI, PSNR and O from it.
#   make bench        ~10 min on 2 cores: the full sweep; rewrites
#                     tests/bench/REPORT.md and tests/bench/accuracy_vs_time.png
#   make bench-quick  ~1 min (CI): small images, 3 runs, sanity checks on the
#                     numbers; writes only $(O)/bench-quick/
# Both first run make PORT=cortex-m O=$(O) size, size-features (not
# bench-quick) and cycles, which build in $(O)/cortex-m/.
.PHONY: bench bench-quick
bench: $(CLI) $(PSNR)
	tests/bench/run.sh --build-root $(O) $(CLI) $(PSNR) $(O)/bench
bench-quick: $(CLI) $(PSNR)
	tests/bench/run.sh --quick --build-root $(O) $(CLI) $(PSNR) $(O)/bench-quick

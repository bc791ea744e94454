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

# POV-Ray's sample scenes (Debian package povray-examples): how many load and
# how many render within 40 dB of POV-Ray; writes $(O)/examples/REACH.md.
.PHONY: examples
examples: $(CLI) $(PSNR)
	python3 tests/examples/reach.py $(CLI) $(PSNR) $(O)/examples

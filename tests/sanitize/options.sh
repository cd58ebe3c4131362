# Sourced by scripts/sanitize and scripts/fuzz: how the sanitizer runtimes report. Every finding
# ends the process with a stack (the builds also pass -fno-sanitize-recover=all), leaks are
# checked at exit, and the checks that cost little beyond ASan's own are on.
sanitize_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:strict_string_checks=1:print_summary=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:report_error_type=1"
export LSAN_OPTIONS="suppressions=$sanitize_dir/lsan.supp:print_suppressions=0"
# clang's runtimes need llvm-symbolizer for file:line (GCC's have their own symbolizer)
if [ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
fi

// Fuzz target: the results-store reader. An input is a results.sqlite file, opened read-only
// as `solobench report` opens one, and read: every episode row, every run's provenance, the
// hashes --resume would skip.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "harness/run/result_store.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace solobench;
  const std::filesystem::path file = fuzz::WorkDir("store") / "results.sqlite";
  // SQLite would take a journal or WAL file the last input left for part of this one
  for (const char* suffix : {"-journal", "-wal", "-shm"})
    std::filesystem::remove(file.string() + suffix);
  fuzz::WriteFile(file, fuzz::AsText(data, size));
  try {
    const run::ResultStore store(file, run::ResultStore::Mode::kReadOnly);
    store.Records();
    store.RunProvenance();
    store.FinishedHashes();
  } catch (const std::exception&) {
    // not a result store, or a damaged one, said in a message: what the reader is meant to do
  }
  return 0;
}

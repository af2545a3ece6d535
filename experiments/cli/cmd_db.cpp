// strm db: run folders into one SQLite file (experiments/results_db.hpp).
#include <cstdio>

#include "experiments/cli/args.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/results_db.hpp"

namespace strm::cli {

int cmdDb(int argc, char** argv, const variants::Registry&) {
  Args args("db", "OUT.sqlite RUN_FOLDER...",
            "Adds run folders (a sweep's, a shard's or a merged one; cycles.csv or cycles.csv.gz)\n"
            "to the SQLite database OUT.sqlite, creating it when missing. Tables: runs (one row\n"
            "per folder: run_id, folder, name, scenario, shard, schema_version, trials, cycles,\n"
            "imported, fingerprint, the whole meta.json and the two CSV headers), trials and "
            "cycles (run_id, then the\n"
            "columns of the folder's CSV headers; numbers as numbers, inf as infinity, empty as\n"
            "NULL). Appends to an existing database; a folder already in it (the same meta.json)\n"
            "is refused, and on any error nothing is added. analysis/strm_results.py and strm's\n"
            "Python module read the database as they read a folder (docs/python.md).");
  args.positional("OUT.sqlite RUN_FOLDER...", "the database file, then the run folders", 2, -1);
  if (!args.parse(argc, argv)) return 0;
  const auto& p = args.positionals();
  const std::vector<std::string> folders(p.begin() + 1, p.end());
  long long trials = 0, cycles = 0;
  for (const experiments::DbImport& r : experiments::importRunFolders(p[0], folders)) {
    std::printf("%s: run %lld, %lld trials, %lld cycles\n", r.folder.c_str(), r.run_id, r.trials,
                r.cycles);
    trials += r.trials;
    cycles += r.cycles;
  }
  std::printf("added %zu run folders (%lld trials, %lld cycles) to %s\n", folders.size(), trials,
              cycles, p[0].c_str());
  return 0;
}

}  // namespace strm::cli

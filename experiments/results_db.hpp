#pragma once
// Run folders in one SQLite file (`strm db`, docs/python.md): the tables
//   runs    run_id, folder, name, scenario, shard, schema_version, trials, cycles, imported,
//           fingerprint (meta.json's, as JSON text), meta_json (the whole meta.json),
//           trials_columns, cycles_columns (the folder's CSV headers, so a reader gets exactly
//           the folder's columns back)
//   trials  run_id, then every column of the folders' trials.csv headers
//   cycles  run_id, then every column of their cycles.csv (or cycles.csv.gz) headers
// The columns come from each file's header, not from this build's schema, so folders of other
// schema versions (each row's schema_version says which) go into one database: a column one
// folder lacks is NULL in its rows. A column is stored as numbers (integers where every cell is
// one; "inf" as infinity; empty cells and "nan" as NULL) when every non-empty cell of it in the
// folder is a number, else as text as written.
#include <string>
#include <vector>

namespace strm::experiments {

/// What one folder added to the database.
struct DbImport {
  std::string folder;
  long long run_id = 0;
  long long trials = 0;
  long long cycles = 0;
};

/// Adds each run folder (a sweep's, a shard's or a merged one: meta.json, trials.csv and
/// cycles.csv or cycles.csv.gz) to the database at `db_path`, created when missing, all in one
/// transaction: on any error nothing is added. InputError (one line, naming the folder or the
/// file and line) when a folder is not a run folder, is still being written (its lock is held),
/// is already in the database (the same meta.json: a folder copied or named twice too), or holds
/// a row whose cell count differs from its header's; and when `db_path` is not a SQLite file or
/// one whose `runs` table is not strm's. A cut-off last line (an interrupted write) is skipped,
/// as a resumed sweep drops it.
std::vector<DbImport> importRunFolders(const std::string& db_path,
                                       const std::vector<std::string>& folders);

}  // namespace strm::experiments

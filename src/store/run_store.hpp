// store: the run store, the only code that includes SQLite. It owns the results database:
// runs, agent-episodes, attack steps and training iterations (docs/results-schema.md).
// WAL journal, prepared statements, rows buffered in memory and written by flush() in one
// transaction, so a killed run leaves a valid database holding everything flushed so far.
#pragma once

#include "core/records.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace starling {

struct RunInfo {
  std::string command;         // "simulate", "train", "eval"
  std::string scenario;        // scenario directory name
  std::string config_ini;      // the whole resolved configuration, INI text
  std::uint64_t seed = 0;
  std::string git_commit;      // of the starling build
  std::string sumo_version;
  std::string torch_version;   // empty when built without LibTorch
};

enum class RunStatus { Running, Completed, Failed };

class RunStore {
 public:
  // Opens (creating if needed) the database at path and its schema. Throws InputError when the
  // path cannot be opened or holds a database of another schema.
  explicit RunStore(const std::string& path);
  ~RunStore();
  RunStore(const RunStore&) = delete;
  RunStore& operator=(const RunStore&) = delete;

  // Inserts the run row (status running, start time now) and returns its run_id.
  std::int64_t begin_run(const RunInfo& info);
  void add(const AgentEpisodeRecord& row);  // buffered for run begun last
  void add(const AttackStepRecord& row);
  void add(const IterationRecord& row);
  void flush();  // writes buffered rows in one transaction
  // Flushes, then sets status, end time and message.
  void end_run(RunStatus status, const std::string& message = "");

  std::int64_t run_id() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling

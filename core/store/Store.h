#pragma once
// Durable sessions in one SQLite database (Qt SQL): schema version with migrations, WAL, foreign keys.
// Every change is its own transaction, so a crash or power cut loses nothing that was saved.
// Results and exports are recorded with what produced them; a session with an export is not edited
// in place: editing it starts a new revision linked to the old one.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "session/Session.h"

namespace wirecal::store {

struct SessionRow {
  std::string id, name, cell, operator_name, created, status, reference;
  std::vector<std::string> robots;
  int samples = 0;
  std::string revision_of;                 // the session this one revises, or empty
  std::optional<std::string> result_json;  // the latest result (wirecal.result/1), when solved
};

struct ResultRecord {
  std::string method;        // frame method
  std::string options_json;  // the options that produced it
  std::string software;      // e.g. "WireCal 0.1.0"
  std::string input_hash;    // SHA-256 of the session's samples as solved
  std::string json;          // the wirecal.result/1 document
  std::string created;       // ISO 8601, set by the store
};

struct ExportRecord {
  std::string format, text, operator_name;
  std::string created, hash;  // set by the store
};

// History search. Empty fields match everything; `text` matches (case-insensitively) the session's
// id, name, cell, operator or a robot's name; dates are compared on the ISO 8601 day (YYYY-MM-DD),
// both ends included.
struct SessionFilter {
  std::string text, cell, robot, operator_name, from_day, to_day;
};

class Store {
 public:
  // Opens (creating when absent) the database at path. Refuses, without touching the file, anything
  // that is not a WireCal database or is newer than this software; nullptr with `error` then.
  static std::unique_ptr<Store> open(const std::string& path, std::string* error);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  static int schemaVersion();  // of this software
  // Where the wizard keeps its sessions by default: $WIRECAL_DATA_DIR, else "sessions" in the
  // application data folder (~/.local/share/WireCal/WireCal on Linux). The caller sets the
  // organisation and application name to "WireCal" first, as the wizard and the command line do.
  static std::string defaultDataDir();
  // The default database, the same for the wizard and the command line: $WIRECAL_DB, else
  // wirecal.sqlite in defaultDataDir().
  static std::string defaultPath();

  // Inserts or replaces a whole session (setup, samples and deleted samples) in one transaction.
  bool saveSession(const session::Session& s, std::string* error);
  // The session without its samples (name, cell, operator, reference, status, sensor, robots, points).
  bool saveSetup(const session::Session& s, std::string* error);
  // One sample, one transaction: inserted, or updated in place when (robot, point, sample) exists.
  bool saveSample(const std::string& session_id, const session::Sample& sample, std::string* error);
  // A deleted sample is kept, marked deleted, so that its number is never used again (loadSession gives
  // it in deleted_samples); restoreSample brings it back. Unknown samples are an error.
  bool deleteSample(const std::string& session_id, const std::string& robot, int point, int sample,
                    std::string* error);
  bool restoreSample(const std::string& session_id, const std::string& robot, int point, int sample,
                     std::string* error);
  std::optional<session::Session> loadSession(const std::string& id, std::string* error) const;
  std::vector<SessionRow> listSessions(const SessionFilter& filter = {}) const;
  bool hasExports(const std::string& session_id) const;
  // The session this one revises (empty when it is an original or unknown).
  std::string revisionOf(const std::string& session_id) const;
  // A copy of the session under a new id and name (session::revisionName) that links to it (for edits
  // after an export).
  std::optional<session::Session> startRevision(const std::string& session_id, std::string* error);
  bool recordResult(const std::string& session_id, const ResultRecord& r, std::string* error);
  bool recordExport(const std::string& session_id, const ExportRecord& e, std::string* error);
  std::optional<ResultRecord> latestResult(const std::string& session_id) const;
  std::vector<ExportRecord> exports(const std::string& session_id) const;  // oldest first

 private:
  Store();
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace wirecal::store

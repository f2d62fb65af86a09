// A thin RAII layer over the SQLite C API: a connection and prepared
// statements, errors as LogError with SQLite's message. Internal to swarm_log.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace swarm::log {

class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Statement {
 public:
  Statement() = default;
  Statement(sqlite3* db, std::string_view sql);  // throws LogError
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  // Parameters are 1-based as in SQLite. Text is NOT copied: the buffer must
  // live until the next Step()/Reset() (the writer binds fields of a queued
  // row, which outlives the insert).
  void BindInt(int i, int64_t v);
  void BindDouble(int i, double v);  // non-finite binds NULL
  void BindText(int i, std::string_view v);
  void BindNull(int i);
  // Returns true for a row (SQLITE_ROW), false for done. Throws on error.
  bool Step();
  // Like Step() but returns the SQLite result code instead of throwing.
  int TryStep();
  void Reset();  // reset + clear bindings

  int64_t ColumnInt(int i) const;
  double ColumnDouble(int i) const;
  std::string ColumnText(int i) const;
  bool ColumnIsNull(int i) const;

 private:
  sqlite3_stmt* stmt_ = nullptr;
  sqlite3* db_ = nullptr;
};

class Database {
 public:
  enum class Mode { kReadWriteCreate, kReadOnly };
  Database(const std::string& path, Mode mode);  // throws LogError naming the path
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  ~Database();

  void Exec(std::string_view sql);  // throws LogError
  Statement Prepare(std::string_view sql) { return Statement(db_, sql); }
  int64_t UserVersion();
  std::string ErrorMessage() const;
  sqlite3* handle() const { return db_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace swarm::log

#include "evosun/store/sqlite.hpp"

#include <stdexcept>

namespace evosun::sql {

Db::Db(const std::filesystem::path& path, bool create) {
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open " + path.string() + ": " + msg);
  }
  sqlite3_busy_timeout(db_, 10000);
  // Durability: a generation that was reported committed survives a crash or power cut.
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=FULL");
  exec("PRAGMA foreign_keys=ON");
}

Db::~Db() {
  if (db_ != nullptr) sqlite3_close(db_);
}

void Db::fail(const std::string& what) const {
  throw std::runtime_error("run database: " + what + ": " + sqlite3_errmsg(db_));
}

void Db::exec(std::string_view sql) {
  char* err = nullptr;
  const std::string s(sql);
  if (sqlite3_exec(db_, s.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err != nullptr ? err : "?";
    sqlite3_free(err);
    throw std::runtime_error("run database: " + msg + " in: " + s);
  }
}

Statement::Statement(Db& db, std::string_view sql) : db_(db.handle()), sql_(sql) {
  if (sqlite3_prepare_v2(db_, sql_.c_str(), static_cast<int>(sql_.size()), &stmt_, nullptr) != SQLITE_OK)
    db.fail("cannot prepare '" + sql_ + "'");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

namespace {
void check(sqlite3* db, int rc, const std::string& sql) {
  if (rc != SQLITE_OK) throw std::runtime_error("run database: " + std::string(sqlite3_errmsg(db)) + " in: " + sql);
}
}  // namespace

Statement& Statement::bind(int i, std::int64_t v) {
  check(db_, sqlite3_bind_int64(stmt_, i, v), sql_);
  return *this;
}
Statement& Statement::bind(int i, double v) {
  check(db_, sqlite3_bind_double(stmt_, i, v), sql_);
  return *this;
}
Statement& Statement::bind(int i, std::string_view t) {
  check(db_, sqlite3_bind_text(stmt_, i, t.data(), static_cast<int>(t.size()), SQLITE_TRANSIENT), sql_);
  return *this;
}
Statement& Statement::bind_blob(int i, std::string_view b) {
  check(db_, sqlite3_bind_blob(stmt_, i, b.data(), static_cast<int>(b.size()), SQLITE_TRANSIENT), sql_);
  return *this;
}
Statement& Statement::bind_null(int i) {
  check(db_, sqlite3_bind_null(stmt_, i), sql_);
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  throw std::runtime_error("run database: " + std::string(sqlite3_errmsg(db_)) + " in: " + sql_);
}

void Statement::run() {
  while (step()) {}
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::int64(int c) const { return sqlite3_column_int64(stmt_, c); }
double Statement::real(int c) const { return sqlite3_column_double(stmt_, c); }
std::optional<double> Statement::optional_real(int c) const {
  if (sqlite3_column_type(stmt_, c) == SQLITE_NULL) return std::nullopt;
  return sqlite3_column_double(stmt_, c);
}
std::string Statement::text(int c) const {
  const auto* p = sqlite3_column_text(stmt_, c);
  return p != nullptr
             ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c)))
             : std::string();
}
std::string Statement::blob(int c) const {
  const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt_, c));
  return p != nullptr ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c))) : std::string();
}

}  // namespace evosun::sql

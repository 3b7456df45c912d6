#include "postgres_connection.hpp"

#include <libpq-fe.h>

#include <charconv>
#include <cstdlib>

namespace percept::server::pg {
namespace {

// libpq's messages end with a newline and may span lines; keep the first line.
std::string first_line(const char* message) {
  std::string m = message ? message : "";
  const auto nl = m.find('\n');
  if (nl != std::string::npos) m.resize(nl);
  return m.empty() ? "unknown error" : m;
}

}  // namespace

std::string to_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Result::~Result() { PQclear(r_); }
int Result::rows() const { return PQntuples(r_); }
bool Result::is_null(int row, int col) const { return PQgetisnull(r_, row, col) != 0; }
std::string Result::text(int row, int col) const {
  return std::string(PQgetvalue(r_, row, col), static_cast<std::size_t>(PQgetlength(r_, row, col)));
}
std::int64_t Result::integer(int row, int col) const {
  return std::strtoll(PQgetvalue(r_, row, col), nullptr, 10);
}
double Result::real(int row, int col) const {
  return std::strtod(PQgetvalue(r_, row, col), nullptr);
}
std::int64_t Result::affected() const { return std::strtoll(PQcmdTuples(r_), nullptr, 10); }

Connection::Connection(const std::string& url) : url_(url) { open(); }

Connection::~Connection() { PQfinish(conn_); }

void Connection::open() {
  // connect_timeout first: a value in the URL overrides it. The URL itself is never repeated
  // in a message (it may hold a password); host, port and database name are.
  const char* keys[] = {"connect_timeout", "application_name", "dbname", nullptr};
  const char* values[] = {"10", "percept", url_.c_str(), nullptr};
  conn_ = PQconnectdbParams(keys, values, /*expand_dbname=*/1);
  if (!conn_) throw RuntimeError("cannot connect to PostgreSQL: out of memory");
  if (PQstatus(conn_) != CONNECTION_OK) {
    const std::string message = first_line(PQerrorMessage(conn_));
    PQfinish(conn_);
    conn_ = nullptr;
    throw Error("cannot connect to PostgreSQL: " + message, "", true);
  }
  prepared_.clear();
  // Durable commits whatever the server's default, and no transaction left open for long by
  // a front end that hangs (one that dies is rolled back when its socket closes).
  run("SET synchronous_commit = on; SET idle_in_transaction_session_timeout = '60s';"
      " SET client_min_messages = warning");
}

bool Connection::broken() const { return !conn_ || PQstatus(conn_) != CONNECTION_OK; }

void Connection::reconnect() {
  PQfinish(conn_);
  conn_ = nullptr;
  open();
}

void Connection::fail(const std::string& what, pg_result* r) {
  const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
  const char* primary = r ? PQresultErrorField(r, PG_DIAG_MESSAGE_PRIMARY) : nullptr;
  std::string message = primary ? std::string(primary) : first_line(PQerrorMessage(conn_));
  std::string sqlstate = state ? state : "";
  PQclear(r);
  const bool lost = broken();
  throw Error("database (PostgreSQL): " + what + ": " + message, std::move(sqlstate), lost);
}

Result Connection::exec(const std::string& sql, const std::vector<Param>& params) {
  if (!conn_) open();
  auto it = prepared_.find(sql);
  if (it == prepared_.end()) {
    std::string name = "s";
    name += std::to_string(prepared_.size() + 1);
    pg_result* r =
        PQprepare(conn_, name.c_str(), sql.c_str(), static_cast<int>(params.size()), nullptr);
    if (PQresultStatus(r) != PGRES_COMMAND_OK) fail("preparing a statement", r);
    PQclear(r);
    it = prepared_.emplace(sql, name).first;
  }
  std::vector<const char*> values;
  values.reserve(params.size());
  for (const auto& p : params) values.push_back(p ? p->c_str() : nullptr);
  pg_result* r = PQexecPrepared(conn_, it->second.c_str(), static_cast<int>(values.size()),
                                values.data(), nullptr, nullptr, 0);
  const auto status = PQresultStatus(r);
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) fail("a statement failed", r);
  return Result(r);
}

void Connection::run(const std::string& sql) {
  if (!conn_) open();
  pg_result* r = PQexec(conn_, sql.c_str());
  const auto status = PQresultStatus(r);
  if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) fail("a statement failed", r);
  PQclear(r);
}

Transaction::~Transaction() {
  if (done_) return;
  try {
    c_.run("ROLLBACK");
  } catch (...) {  // a lost connection has rolled back already
  }
}

Pool::Lease Pool::lease() {
  std::unique_ptr<Connection> c;
  {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return !idle_.empty() || opened_ < size_; });
    if (!idle_.empty()) {
      c = std::move(idle_.back());
      idle_.pop_back();
    } else {
      ++opened_;
    }
  }
  try {
    if (!c)
      c = std::make_unique<Connection>(url_);
    else if (c->broken())
      c->reconnect();
  } catch (...) {
    std::lock_guard lock(mutex_);
    --opened_;
    cv_.notify_one();
    throw;
  }
  return Lease(*this, std::move(c));
}

void Pool::give_back(std::unique_ptr<Connection> c) {
  if (!c) return;
  std::lock_guard lock(mutex_);
  idle_.push_back(std::move(c));
  cv_.notify_one();
}

}  // namespace percept::server::pg

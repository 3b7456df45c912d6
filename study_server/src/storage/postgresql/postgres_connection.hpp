#pragma once
// A thin RAII layer over libpq for the PostgreSQL store: one connection (statements prepared
// once per connection, text parameters and results), its results, and a pool of connections
// shared by the request threads. Every failure is a RuntimeError naming what was being done,
// with PostgreSQL's own message (never a pointer or a libpq struct).
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "percept/core/errors.hpp"

struct pg_conn;
struct pg_result;

namespace percept::server::pg {

// A failed statement; `sqlstate` is the five-character SQLSTATE ("23505": unique violation),
// empty when the connection itself failed.
class Error : public RuntimeError {
 public:
  Error(const std::string& message, std::string sqlstate, bool connection_lost)
      : RuntimeError(message), sqlstate(std::move(sqlstate)), connection_lost(connection_lost) {}
  std::string sqlstate;
  bool connection_lost;
};

// A statement parameter: text, or SQL NULL.
using Param = std::optional<std::string>;
std::string to_text(double v);  // shortest text that reads back as the same double
inline Param param(std::int64_t v) { return std::to_string(v); }
inline Param param(int v) { return std::to_string(v); }
inline Param param(double v) { return to_text(v); }
inline Param param(const std::string& v) { return v; }
inline Param param(const char* v) { return std::string(v); }

class Result {
 public:
  explicit Result(pg_result* r) : r_(r) {}
  ~Result();
  Result(Result&& o) noexcept : r_(o.r_) { o.r_ = nullptr; }
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;
  int rows() const;
  bool is_null(int row, int col) const;
  std::string text(int row, int col) const;
  std::int64_t integer(int row, int col) const;
  double real(int row, int col) const;
  std::int64_t affected() const;  // rows changed by an UPDATE / INSERT / DELETE

 private:
  pg_result* r_;
};

class Connection {
 public:
  // `url`: a libpq connection URI or keyword string (postgresql://user@host:port/db?…).
  explicit Connection(const std::string& url);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Runs one statement (prepared on first use on this connection) with text parameters.
  Result exec(const std::string& sql, const std::vector<Param>& params = {});
  // Runs statements without parameters (several separated by ';' are allowed).
  void run(const std::string& sql);
  // True when the connection was lost; reconnect() opens it again.
  bool broken() const;
  void reconnect();

 private:
  void open();
  [[noreturn]] void fail(const std::string& what, pg_result* r);
  std::string url_;
  pg_conn* conn_ = nullptr;
  std::unordered_map<std::string, std::string> prepared_;  // sql -> statement name
};

// BEGIN … COMMIT on one connection, rolled back if an exception leaves the scope.
class Transaction {
 public:
  explicit Transaction(Connection& c) : c_(c) { c_.run("BEGIN"); }
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    done_ = true;  // a failed COMMIT leaves nothing to roll back
    c_.run("COMMIT");
  }

 private:
  Connection& c_;
  bool done_ = false;
};

// Connections opened on demand (at most `size`), lent one at a time; a broken one is reopened
// when next lent.
class Pool {
 public:
  Pool(std::string url, std::size_t size) : url_(std::move(url)), size_(size) {}
  class Lease {
   public:
    Lease(Pool& pool, std::unique_ptr<Connection> c) : pool_(pool), c_(std::move(c)) {}
    ~Lease() { pool_.give_back(std::move(c_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Connection& operator*() { return *c_; }
    Connection* operator->() { return c_.get(); }

   private:
    Pool& pool_;
    std::unique_ptr<Connection> c_;
  };
  Lease lease();

 private:
  void give_back(std::unique_ptr<Connection> c);
  std::string url_;
  std::size_t size_, opened_ = 0;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::unique_ptr<Connection>> idle_;
};

}  // namespace percept::server::pg

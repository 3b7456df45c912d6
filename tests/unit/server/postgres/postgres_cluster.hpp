#pragma once
// A throw-away PostgreSQL cluster for tests: initdb in a temp dir, the server on a private
// loopback port (its unix socket in the same dir), trust authentication for the user
// "percept". initdb and pg_ctl refuse to run as root, so as root (CI) they run through
// `runuser -u postgres` on a dir owned by that user. A watchdog process stops the server and
// removes the dir when the test process ends in any way (return, exception, abort, SIGKILL by
// ctest's timeout): it waits for EOF on a pipe whose only writer is this process.
#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <libpq-fe.h>

namespace percept::test {

namespace pgfs = std::filesystem;

// A loopback TCP port that was free a moment ago (bind to 0, read it back, close).
inline unsigned short free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    throw std::runtime_error("no free loopback port");
  ::close(fd);
  return ntohs(a.sin_port);
}

// The folder of initdb / pg_ctl (Debian: /usr/lib/postgresql/15/bin; PERCEPT_PG_BIN overrides
// it), or empty.
inline pgfs::path postgres_bin_dir() {
  if (const char* env = std::getenv("PERCEPT_PG_BIN")) return env;
  for (const char* v : {"15", "16", "17", "14", "13"}) {
    const pgfs::path dir = pgfs::path("/usr/lib/postgresql") / v / "bin";
    if (pgfs::exists(dir / "initdb") && pgfs::exists(dir / "pg_ctl")) return dir;
  }
  return {};
}

// Why PostgreSQL tests cannot run here, or nothing.
inline std::optional<std::string> postgres_missing() {
  const pgfs::path bin = postgres_bin_dir();
  if (bin.empty() || !pgfs::exists(bin / "initdb") || !pgfs::exists(bin / "pg_ctl"))
    return "the PostgreSQL server binaries (initdb, pg_ctl) are not installed: apt-get install "
           "postgresql (scripts/debian-packages.txt, group test)";
  if (geteuid() == 0 && !getpwnam("postgres"))
    return "running as root, and there is no 'postgres' user to run initdb as";
  return std::nullopt;
}

inline std::string tail_of(const pgfs::path& log) {
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  const std::string all = s.str();
  return all.size() > 2000 ? all.substr(all.size() - 2000) : all;
}

class PostgresCluster {
 public:
  PostgresCluster() {
    const pgfs::path bin = postgres_bin_dir();
    // /tmp, not $TMPDIR: the postgres user must be able to reach it.
    std::string pattern = "/tmp/percept-pg-XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    dir_ = pattern;
    std::string as;  // how the server tools are run
    if (geteuid() == 0) {
      const passwd* pw = getpwnam("postgres");
      if (!pw || ::chown(dir_.c_str(), pw->pw_uid, pw->pw_gid) != 0)
        throw std::runtime_error("cannot hand " + dir_.string() + " to the postgres user");
      as = "runuser -u postgres -- ";
    }
    pg_ctl_ = as + (bin / "pg_ctl").string() + " -D " + (dir_ / "data").string();
    start_watchdog();
    try {
      start(as, bin);
    } catch (...) {
      shut_down();  // stops what started and removes the dir now
      throw;
    }
  }
  ~PostgresCluster() { shut_down(); }
  PostgresCluster(const PostgresCluster&) = delete;
  PostgresCluster& operator=(const PostgresCluster&) = delete;

 private:
  void shut_down() {
    if (watchdog_pipe_ < 0) return;
    ::close(watchdog_pipe_);  // EOF: the watchdog stops the server and removes the dir
    watchdog_pipe_ = -1;
    int status = 0;
    waitpid(watchdog_, &status, 0);
  }
  void start(const std::string& as, const pgfs::path& bin) {
    run(as + (bin / "initdb").string() + " -D " + (dir_ / "data").string() +
            " -U percept -A trust -E UTF8 --no-sync --no-instructions",
        "initdb");
    // A port taken between free_port() and the start makes pg_ctl fail: try a few.
    for (int attempt = 0;; ++attempt) {
      port = free_port();
      const std::string options =
          "-c port=" + std::to_string(port) +
          " -c listen_addresses=127.0.0.1 -c unix_socket_directories=" + dir_.string() +
          " -c max_connections=200";
      const std::string cmd = pg_ctl_ + " -l " + (dir_ / "server.log").string() + " -w -t 30 -o '" +
                              options + "' start";
      if (std::system((cmd + " >" + (dir_ / "pg_ctl.log").string() + " 2>&1").c_str()) == 0) break;
      if (attempt == 3)
        throw std::runtime_error("pg_ctl start failed: " + tail_of(dir_ / "server.log") +
                                 tail_of(dir_ / "pg_ctl.log"));
    }
  }

 public:
  // A fresh empty database; returns its URL.
  std::string create_database(const std::string& name) {
    PGconn* c = PQconnectdb(url("postgres").c_str());
    if (PQstatus(c) != CONNECTION_OK) {
      const std::string message = PQerrorMessage(c);
      PQfinish(c);
      throw std::runtime_error("cannot connect to the test cluster: " + message);
    }
    PGresult* r = PQexec(c, ("CREATE DATABASE " + name).c_str());
    const bool ok = PQresultStatus(r) == PGRES_COMMAND_OK;
    const std::string message = PQerrorMessage(c);
    PQclear(r);
    PQfinish(c);
    if (!ok) throw std::runtime_error("CREATE DATABASE " + name + ": " + message);
    return url(name);
  }
  std::string url(const std::string& db) const {
    return "postgresql://percept@127.0.0.1:" + std::to_string(port) + "/" + db;
  }
  const pgfs::path& dir() const { return dir_; }

  unsigned short port = 0;

 private:
  void run(const std::string& cmd, const std::string& what) {
    const pgfs::path log = "/tmp/" + dir_.filename().string() + "-" + what + ".log";
    const int rc = std::system((cmd + " >" + log.string() + " 2>&1").c_str());
    const std::string out = tail_of(log);
    pgfs::remove(log);
    if (rc != 0) throw std::runtime_error(what + " failed: " + out);
  }
  void start_watchdog() {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    const std::string script =
        "read _; " + pg_ctl_ + " -m immediate -t 10 stop >/dev/null 2>&1; rm -rf " + dir_.string();
    watchdog_ = fork();
    if (watchdog_ == 0) {
      dup2(fds[0], 0);  // the only descriptor it keeps of the pipe; the writer stays ours
      setsid();         // a signal to the test's process group does not stop the cleanup
      execl("/bin/sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    ::close(fds[0]);
    watchdog_pipe_ = fds[1];
    if (watchdog_ < 0) throw std::runtime_error("fork failed");
  }

  pgfs::path dir_;
  std::string pg_ctl_;
  pid_t watchdog_ = -1;
  int watchdog_pipe_ = -1;
};

// Runs one SQL query and returns the first column of every row (tests only).
inline std::vector<std::string> query_column(const std::string& url, const std::string& sql) {
  PGconn* c = PQconnectdb(url.c_str());
  if (PQstatus(c) != CONNECTION_OK) {
    const std::string message = PQerrorMessage(c);
    PQfinish(c);
    throw std::runtime_error("cannot connect: " + message);
  }
  PGresult* r = PQexec(c, sql.c_str());
  if (PQresultStatus(r) != PGRES_TUPLES_OK) {
    const std::string message = PQerrorMessage(c);
    PQclear(r);
    PQfinish(c);
    throw std::runtime_error(sql + ": " + message);
  }
  std::vector<std::string> out;
  for (int i = 0; i < PQntuples(r); ++i) out.emplace_back(PQgetvalue(r, i, 0));
  PQclear(r);
  PQfinish(c);
  return out;
}

}  // namespace percept::test

namespace percept::test {

// One cluster per test binary, started by the first test that asks for it and stopped at exit
// (or by its watchdog, however the binary ends).
inline PostgresCluster& shared_cluster() {
  static PostgresCluster cluster;
  return cluster;
}

// A fresh, empty place for one test's study: a schema of the cluster's "percept" database,
// selected by the URL (`options=-csearch_path=…`, as docs/study-server.md describes). Much
// faster than a database per test (CREATE DATABASE copies a template and checkpoints).
inline std::string fresh_database(const std::string& prefix) {
  static const std::string base = shared_cluster().create_database("percept");
  static std::atomic<int> n{0};
  std::string schema = prefix;
  schema.append("_").append(std::to_string(n++));
  PGconn* c = PQconnectdb(base.c_str());
  PGresult* r = PQexec(c, ("CREATE SCHEMA " + schema).c_str());
  const bool ok = PQresultStatus(r) == PGRES_COMMAND_OK;
  const std::string message = PQerrorMessage(c);
  PQclear(r);
  PQfinish(c);
  if (!ok) throw std::runtime_error("CREATE SCHEMA " + schema + ": " + message);
  return base + "?options=-csearch_path%3D" + schema;
}

}  // namespace percept::test

#pragma once
// A `percept serve` child process on an ephemeral loopback port, and a small blocking HTTP
// client for talking to it (tests only).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

extern char** environ;

namespace percept::test {

namespace fs = std::filesystem;

inline fs::path temp_dir(const std::string& name) {
  std::string pattern = (fs::temp_directory_path() / ("percept-" + name + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

inline void make_study(const fs::path& dir, const std::string& kind) {
  const std::string cmd = std::string(PERCEPT_SOURCE_DIR) +
                          "/tests/unit/server/make_test_study.sh '" + dir.string() + "' " + kind;
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cannot build the test study");
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ServerProcess {
 public:
  // `wrapper` runs the server through another program (e.g. prlimit ... --).
  ServerProcess(const fs::path& study, const fs::path& db, const fs::path& work,
                std::vector<std::string> extra = {}, std::vector<std::string> wrapper = {}) {
    const fs::path port_file = work / "port";
    fs::remove(port_file);
    out_ = work / "server.out";
    std::vector<std::string> args = {
        PERCEPT_EXECUTABLE, "serve", study.string(), "--db", db.string(), "--port", "0",
        "--port-file", port_file.string(),
        // The thesis templates keep their contact placeholder in the tests' built studies.
        "--allow-placeholder-contact"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.begin(), wrapper.begin(), wrapper.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, (work / "server.err").c_str(),
                                     O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("cannot start percept serve");
    posix_spawn_file_actions_destroy(&actions);
    for (int i = 0; i < 400 && !fs::exists(port_file); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    if (!fs::exists(port_file)) throw std::runtime_error("percept serve did not start");
    port = static_cast<unsigned short>(std::stoi(slurp(port_file)));
  }
  ~ServerProcess() {
    if (pid_ > 0) stop(SIGKILL);
  }
  // Sends `sig` and waits; returns the exit status as run_process reports it.
  int stop(int sig = SIGTERM) {
    ::kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  bool alive() const { return pid_ > 0 && ::kill(pid_, 0) == 0; }
  pid_t pid() const { return pid_; }
  // User + system CPU time the server has used (from /proc).
  double cpu_seconds() const {
    std::istringstream stat(slurp("/proc/" + std::to_string(pid_) + "/stat"));
    std::string field;
    std::vector<std::string> fields;
    while (stat >> field) fields.push_back(field);
    if (fields.size() < 15) return 0;
    return static_cast<double>(std::stoll(fields[13]) + std::stoll(fields[14])) /
           static_cast<double>(sysconf(_SC_CLK_TCK));
  }
  std::string output() const { return slurp(out_); }

  unsigned short port = 0;

 private:
  pid_t pid_ = -1;
  fs::path out_;
};

struct Reply {
  int status = 0;  // 0: the connection closed without an answer
  std::string body;
  std::string header(const std::string& name) const {
    const auto it = headers.find(name);
    return it == headers.end() ? "" : it->second;
  }
  std::map<std::string, std::string> headers;
};

// One request on a fresh connection (or on `stream` if given).
inline Reply request(unsigned short port, const std::string& method, const std::string& target,
                     const std::string& body = "",
                     const std::map<std::string, std::string>& headers = {}) {
  namespace beast = boost::beast;
  namespace http = beast::http;
  boost::asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.expires_after(std::chrono::seconds(20));
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  http::request<http::string_body> req{http::string_to_verb(method), target, 11};
  req.set(http::field::host, "127.0.0.1");
  for (const auto& [k, v] : headers) req.set(k, v);
  req.body() = body;
  if (!body.empty() || method == "POST") req.prepare_payload();
  Reply reply;
  beast::error_code ec;
  http::write(stream, req, ec);
  if (ec) return reply;
  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64u << 20);
  http::read(stream, buffer, parser, ec);
  if (ec) return reply;
  const auto& res = parser.get();
  reply.status = static_cast<int>(res.result_int());
  reply.body = res.body();
  for (const auto& f : res) reply.headers[std::string(f.name_string())] = std::string(f.value());
  return reply;
}

// Raw bytes on a fresh connection; returns what came back before the server closed it.
inline std::string raw_exchange(unsigned short port, const std::string& bytes,
                                std::chrono::milliseconds wait = std::chrono::milliseconds(3000)) {
  boost::asio::io_context ioc;
  boost::beast::tcp_stream stream(ioc);
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  boost::asio::write(stream.socket(), boost::asio::buffer(bytes));
  std::string out;
  char buf[4096];
  stream.expires_after(wait);
  for (;;) {
    boost::beast::error_code ec;
    const std::size_t n = stream.read_some(boost::asio::buffer(buf), ec);
    out.append(buf, n);
    if (ec) break;
  }
  return out;
}

}  // namespace percept::test

#include "served_study.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "../unit/server/server_process.hpp"
#include "api/blinding.hpp"
#include "percept/server/store.hpp"

namespace percept::sim {
namespace fs = std::filesystem;
using nlohmann::json;
namespace beast = boost::beast;
namespace bhttp = beast::http;

// The observers stand for people who know each item's true quality, so they are told the real
// id behind each opaque one (from the study's blinding secret), which no participant can be.
std::map<std::string, std::string> real_ids_of(const fs::path& db, const fs::path& manifest) {
  const std::string secret =
      *server::open_store(db.string(), {.read_only = true})->meta("blinding_secret");
  std::map<std::string, std::string> out;
  const json items = json::parse(test::slurp(manifest))["items"];
  for (const auto& item : items) out[server::opaque_item_id(secret, item["id"])] = item["id"];
  return out;
}

struct ServedStudy::Server {
  Server(const fs::path& study, const fs::path& db, const fs::path& work)
      : process(study, db, work), real_ids(real_ids_of(db, study / "manifest.json")) {}
  test::ServerProcess process;                  // not movable: its destructor kills the child
  std::map<std::string, std::string> real_ids;  // opaque item id → real
};

namespace {

// One keep-alive connection, like a browser tab; reconnects once if the server closed it.
class ApiClient {
 public:
  explicit ApiClient(unsigned short port) : port_(port) {}
  json call(bhttp::verb method, const std::string& target, const json& body, int expected) {
    for (int attempt = 0;; ++attempt) {
      try {
        if (!stream_) connect();
        bhttp::request<bhttp::string_body> req{method, target, 11};
        req.set(bhttp::field::host, "127.0.0.1");
        req.set(bhttp::field::content_type, "application/json");
        if (!token_.empty()) req.set(bhttp::field::authorization, "Bearer " + token_);
        req.keep_alive(true);
        if (!body.is_null()) req.body() = body.dump();
        req.prepare_payload();
        stream_->expires_after(std::chrono::seconds(60));
        bhttp::write(*stream_, req);
        bhttp::response<bhttp::string_body> res;
        bhttp::read(*stream_, buffer_, res);
        if (!res.keep_alive()) stream_.reset();
        if (static_cast<int>(res.result_int()) != expected)
          throw std::runtime_error(std::string(bhttp::to_string(method)) + " " + target +
                                   " answered " + std::to_string(res.result_int()) + ": " +
                                   res.body());
        return json::parse(res.body());
      } catch (const boost::system::system_error&) {
        stream_.reset();
        if (attempt >= 1) throw;
      }
    }
  }
  void set_token(const std::string& token) { token_ = token; }

 private:
  void connect() {
    stream_ = std::make_unique<beast::tcp_stream>(ioc_);
    stream_->connect({boost::asio::ip::make_address("127.0.0.1"), port_});
    stream_->socket().set_option(boost::asio::ip::tcp::no_delay(true));
    buffer_.clear();
  }
  unsigned short port_;
  boost::asio::io_context ioc_;
  std::unique_ptr<beast::tcp_stream> stream_;
  beast::flat_buffer buffer_;
  std::string token_;
};

// One simulated participant from consent to completion.
std::size_t one_observer(unsigned short port, const std::map<std::string, ObserverModel>& models,
                         const RunOptions& o, const std::map<std::string, std::string>& real_ids,
                         std::string& label_out, std::map<std::string, Ranking>& submitted) {
  ApiClient api(port);
  api.call(bhttp::verb::get, "/api/study", json(), 200);
  const json session =
      api.call(bhttp::verb::post, "/api/session",
               {{"language", "en"}, {"recruitment", {{"SIMULATED_OBSERVER", o.tag}}}}, 201);
  api.set_token(session["token"].get<std::string>());
  json state = api.call(bhttp::verb::get, "/api/state", json(), 200);
  const std::string label = state["participant"].get<std::string>();
  label_out = label;
  std::mt19937_64 rng = observer_rng(o.seed, label);
  std::lognormal_distribution<double> duration(std::log(o.median_duration_s * 1000), 0.4);
  std::bernoulli_distribution coin(0.5);
  const ObserverModel null_model;
  std::size_t answers = 0;
  const json tasks = state["tasks"];  // `state` is replaced by each answer's reply
  const int answered = state["answered"].get<int>();
  for (const auto& task : tasks) {
    const int position = task["position"].get<int>();
    if (position <= answered) continue;
    const std::string type = task["type"].get<std::string>(), id = task["id"].get<std::string>();
    std::vector<std::string> items;
    if (task.contains("items"))
      for (const auto& item : task["items"]) items.push_back(item["id"].get<std::string>());
    json answer = {{"trial_id", "sim-" + label + "-" + std::to_string(position)},
                   {"position", position},
                   {"task", id},
                   {"client_duration_ms", std::round(duration(rng))}};
    if (type == "column_ranking" || type == "row_ranking") {
      const auto it = models.find(id);
      std::vector<std::string> real;
      std::map<std::string, std::string> opaque;
      for (const auto& item : items) opaque[real.emplace_back(real_ids.at(item))] = item;
      const Ranking r = rank_items(real, it == models.end() ? null_model : it->second,
                                   task["max_per_column"].get<std::size_t>(), rng);
      json sent = json::array();
      for (const auto& group : r) {
        sent.push_back(json::array());
        for (const auto& item : group) sent.back().push_back(opaque.at(item));
      }
      answer["ranking"] = sent;
      submitted[id] = r;
    } else if (type == "criteria_form") {
      // Criterion k is checked with probability 0.6, 0.45, 0.3, …: something to draw.
      json c = json::object();
      for (const auto& item : items) {
        json e = json::object();
        std::size_t k = 0;
        for (const auto& name : task["criteria"])
          e[name.get<std::string>()] = std::bernoulli_distribution(
              std::max(0.05, 0.6 - 0.15 * static_cast<double>(k++)))(rng);
        c[item] = e;
      }
      answer["criteria"] = c;
    } else {
      json a = json::object();
      for (const auto& q : task["questions"])
        if (q["kind"] == "choice")
          a[q["id"].get<std::string>()] = q["options"][coin(rng) ? 1 : 2]["value"];
      answer["answers"] = a;
    }
    const json reply = api.call(bhttp::verb::post, "/api/answer", answer, 200);
    if (reply["stored"] != "new")
      throw std::runtime_error("answer " + answer["trial_id"].get<std::string>() + " was " +
                               reply["stored"].dump());
    if (reply.contains("completion")) state["completion"] = reply["completion"];
    ++answers;
  }
  if (!state.contains("completion"))
    throw std::runtime_error("participant " + label + " did not complete the study");
  return answers;
}

}  // namespace

int run_percept_quietly(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all = {PERCEPT_EXECUTABLE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + all[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

ServedStudy::ServedStudy(const fs::path& work, const std::string& db_name)
    : work_(work), db_(work / db_name) {
  fs::create_directories(work_);
  if (!fs::exists(study_dir() / "study.json")) {
    const std::string cmd = std::string(PERCEPT_SOURCE_DIR) +
                            "/tests/simulation/make_simulated_study.sh '" + study_dir().string() +
                            "'";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cannot build the simulated study");
  }
  fs::remove(db_);
  server_ = std::make_unique<Server>(study_dir(), db_, work_);
}

ServedStudy::~ServedStudy() { stop(); }

unsigned short ServedStudy::port() const { return server_->process.port; }

void ServedStudy::stop() {
  if (server_ && server_->process.alive()) server_->process.stop(SIGTERM);
}

RunStats ServedStudy::run_observers(const std::map<std::string, ObserverModel>& models,
                                    const RunOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0}, answers{0};
  std::mutex mutex;
  std::string failure;
  std::map<std::string, std::map<std::string, Ranking>> submitted;
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < std::max<std::size_t>(1, o.threads); ++t)
    threads.emplace_back([&] {
      while (next++ < o.observers) {
        try {
          std::string label;
          std::map<std::string, Ranking> mine;
          answers += one_observer(port(), models, o, server_->real_ids, label, mine);
          std::lock_guard lock(mutex);
          submitted[label] = std::move(mine);
        } catch (const std::exception& e) {
          std::lock_guard lock(mutex);
          if (failure.empty()) failure = e.what();
          return;
        }
      }
    });
  for (auto& t : threads) t.join();
  if (!failure.empty()) throw std::runtime_error("a simulated observer failed: " + failure);
  RunStats s;
  s.participants = o.observers;
  s.answers = answers;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.submitted = std::move(submitted);
  return s;
}

fs::path ServedStudy::export_responses(const std::string& name) const {
  const fs::path out = work_ / name;
  const int rc =
      run_percept_quietly({"export", "--db", db_.string(), "--format", "json", "-o", out.string()},
                          work_ / "export.log");
  if (rc != 0)
    throw std::runtime_error("percept export failed: " + test::slurp(work_ / "export.log"));
  return out;
}

}  // namespace percept::sim

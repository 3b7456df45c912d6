// `percept serve` over real HTTP on a loopback port: the participant API's answers to good and
// bad input, static files (ETag, Range, traversal), slow and malformed clients, graceful stop.
#include <gtest/gtest.h>

#include <tuple>

#include "process.hpp"
#include "study_client.hpp"

namespace percept::test {
namespace {

class HttpTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work = new fs::path(temp_dir("http"));
    make_study(*work / "study", "columns");
    server = new ServerProcess(*work / "study", *work / "db.sqlite", *work,
                               {"--read-timeout-ms", "1500", "--body-limit", "16384"});
  }
  static void TearDownTestSuite() {
    EXPECT_EQ(server->stop(SIGTERM), 0) << "graceful stop exits 0";
    delete server;
    fs::remove_all(*work);
    delete work;
  }
  static unsigned short port() { return server->port; }
  static void expect_error(const Reply& r, int status) {
    EXPECT_EQ(r.status, status) << r.body;
    if (r.status >= 400) {
      const auto j = nlohmann::json::parse(r.body, nullptr, false);
      ASSERT_TRUE(j.is_object()) << r.body;
      EXPECT_TRUE(j.contains("error") && j.contains("message")) << r.body;
    }
  }
  static Reply answer(const Session& s, const nlohmann::json& body) {
    return request(port(), "POST", "/api/answer", body.dump(), s.auth());
  }
  static inline fs::path* work = nullptr;
  static inline ServerProcess* server = nullptr;
};

TEST_F(HttpTest, SessionsNeedAValidToken) {
  expect_error(request(port(), "GET", "/api/state"), 401);
  expect_error(request(port(), "GET", "/api/state", "", {{"Authorization", "Bearer nope"}}), 401);
  const Session s = start_session(
      port(), {{"language", "fr"}, {"recruitment", {{"PROLIFIC_PID", "p1"}, {"other", "x"}}}});
  EXPECT_EQ(s.token.size(), 64u);
  const Reply r = request(port(), "GET", "/api/state", "", s.auth());
  ASSERT_EQ(r.status, 200);
  const auto state = nlohmann::json::parse(r.body);
  EXPECT_EQ(state, s.state) << "a reload gets exactly the same assignment";
  EXPECT_EQ(state["language"], "fr");
  EXPECT_FALSE(state.contains("completion"));
  expect_error(request(port(), "POST", "/api/session", R"({"language": "de"})"), 422);
  expect_error(request(port(), "POST", "/api/session", "{oops"), 400);
}

TEST_F(HttpTest, AnswersAreValidatedAndIdempotent) {
  const Session s = start_session(port());
  const auto& tasks = s.state["tasks"];
  const nlohmann::json first = valid_answer(tasks[0], "trial-first-1");

  expect_error(answer(s, nlohmann::json("not an object")), 400);
  expect_error(request(port(), "POST", "/api/answer", "{\"trial_id\": ", s.auth()), 400);
  auto wrong_type = first;
  wrong_type["position"] = "1";
  expect_error(answer(s, wrong_type), 400);
  auto unknown = first;
  unknown["ranking"][0][0] = "S9-nope";
  expect_error(answer(s, unknown), 422);
  auto duplicated = first;
  duplicated["ranking"][1][0] = duplicated["ranking"][0][0];
  expect_error(answer(s, duplicated), 422);
  auto ties = first;
  ties["ranking"] = {{tasks[0]["items"][0]["id"], tasks[0]["items"][1]["id"],
                      tasks[0]["items"][2]["id"], tasks[0]["items"][3]["id"]}};
  for (int i = 4; i < 10; ++i) ties["ranking"].push_back({tasks[0]["items"][i]["id"]});
  const Reply too_many = answer(s, ties);
  expect_error(too_many, 422);
  EXPECT_NE(too_many.body.find("at most 3"), std::string::npos) << too_many.body;
  auto wrong_task = first;
  wrong_task["task"] = tasks[1]["id"];
  expect_error(answer(s, wrong_task), 422);
  expect_error(answer(s, valid_answer(tasks[1], "trial-early-1")), 409);  // position 2 first

  const Reply ok = answer(s, first);
  ASSERT_EQ(ok.status, 200) << ok.body;
  EXPECT_EQ(nlohmann::json::parse(ok.body)["stored"], "new");
  const Reply again = answer(s, first);  // a retry after a lost response
  ASSERT_EQ(again.status, 200);
  EXPECT_EQ(nlohmann::json::parse(again.body)["stored"], "duplicate");
  expect_error(answer(s, valid_answer(tasks[0], "trial-other-1")), 409);  // position taken

  // Another participant cannot use (or overwrite) this participant's trial.
  const Session other = start_session(port());
  auto stolen = valid_answer(other.state["tasks"][0], "trial-first-1");
  expect_error(answer(other, stolen), 409);
  expect_error(request(port(), "POST", "/api/answer", first.dump(),
                       {{"Authorization", "Bearer " + std::string(64, 'a')}}),
               401);

  // Oversized body: 413 (or the connection closed), and the server goes on.
  const Reply big = request(port(), "POST", "/api/answer", std::string(100000, ' '), s.auth());
  EXPECT_TRUE(big.status == 413 || big.status == 0) << big.status;
  EXPECT_EQ(request(port(), "GET", "/api/health").status, 200);
}

TEST_F(HttpTest, CompletionCodeOnlyAfterTheLastAnswer) {
  const Session s = start_session(port());
  const auto& tasks = s.state["tasks"];
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Reply r = answer(s, valid_answer(tasks[i], "trial-done-" + std::to_string(i)));
    ASSERT_EQ(r.status, 200) << r.body;
    // Only where the participant stands, not the whole state again.
    const auto reply = nlohmann::json::parse(r.body);
    EXPECT_FALSE(reply.contains("state"));
    EXPECT_EQ(reply["answered"], i + 1);
    EXPECT_EQ(reply["status"], i + 1 == tasks.size() ? "completed" : "active");
    EXPECT_EQ(reply.contains("completion"), i + 1 == tasks.size());
    if (i + 1 == tasks.size()) {
      EXPECT_EQ(reply["completion"]["code"], "C0DE-10");
    }
  }
  const Reply late = answer(s, valid_answer(tasks[0], "trial-late-01"));
  expect_error(late, 409);
}

TEST_F(HttpTest, StaticFilesEtagAndRanges) {
  const Reply page = request(port(), "GET", "/");
  ASSERT_EQ(page.status, 200);
  EXPECT_EQ(page.header("Content-Type"), "text/html; charset=utf-8");
  const std::string etag = page.header("ETag");
  ASSERT_FALSE(etag.empty());
  EXPECT_EQ(request(port(), "GET", "/", "", {{"If-None-Match", etag}}).status, 304);
  EXPECT_EQ(request(port(), "GET", "/app.js").header("Content-Type"),
            "text/javascript; charset=utf-8");

  const std::string png =
      start_session(port()).state["tasks"][0]["items"][0]["files"]["original"].get<std::string>();
  const Reply full = request(port(), "GET", png);
  ASSERT_EQ(full.status, 200);
  EXPECT_EQ(full.header("Content-Type"), "image/png");
  EXPECT_EQ(full.header("Accept-Ranges"), "bytes");
  const Reply part = request(port(), "GET", png, "", {{"Range", "bytes=4-11"}});
  ASSERT_EQ(part.status, 206);
  EXPECT_EQ(part.body, full.body.substr(4, 8));
  EXPECT_EQ(part.header("Content-Range"), "bytes 4-11/" + std::to_string(full.body.size()));
  const Reply tail = request(port(), "GET", png, "", {{"Range", "bytes=-5"}});
  EXPECT_EQ(tail.body, full.body.substr(full.body.size() - 5));
  for (const char* bad :
       {"bytes=999999-", "bytes=5-2", "bytes=x-y", "pages=1-2", "bytes=0-1,4-5"}) {
    const Reply r = request(port(), "GET", png, "", {{"Range", bad}});
    EXPECT_EQ(r.status, 416) << bad;
    EXPECT_EQ(r.header("Content-Range"), "bytes */" + std::to_string(full.body.size())) << bad;
  }
  // If-Range with another ETag: the whole file.
  EXPECT_EQ(
      request(port(), "GET", png, "", {{"Range", "bytes=0-3"}, {"If-Range", "\"old\""}}).status,
      200);
}

TEST_F(HttpTest, NoWayOutOfTheServedFolders) {
  for (const char* target :
       {"/../../../../etc/passwd", "/%2e%2e/%2e%2e/%2e%2e/etc/passwd", "/%2E%2E%2Fstudy.json",
        "/stimuli/../study.json", "/stimuli/%2e%2e/study.json", "/stimuli/S1/../../study.json",
        "//etc/passwd", "/stimuli//etc/passwd", "/a%00b", "/stimuli/S1/orig_0.png%00.html",
        "/..%5c..%5cetc/passwd", "/stimuli/study.json", "/%", "etc/passwd"}) {
    const Reply r = request(port(), "GET", target);
    EXPECT_TRUE(r.status == 400 || r.status == 404) << target << " → " << r.status;
    EXPECT_EQ(r.body.find("root:"), std::string::npos) << target;
    EXPECT_EQ(r.body.find("percept-study/1"), std::string::npos) << target;
  }
  EXPECT_EQ(request(port(), "POST", "/index.html", "x").status, 405);
  expect_error(request(port(), "GET", "/api/nothing"), 404);
  EXPECT_EQ(request(port(), "GET", "/api/health").status, 200);
}

TEST_F(HttpTest, PeopleGetPagesProgramsGetJson) {
  const auto expect_page = [](const Reply& r, int status) {
    EXPECT_EQ(r.status, status) << r.body;
    EXPECT_EQ(r.header("Content-Type"), "text/html; charset=utf-8");
    EXPECT_NE(r.body.find("<a href=\"/\">"), std::string::npos) << r.body;
    EXPECT_EQ(r.body.find("error"), std::string::npos) << "no internal detail: " << r.body;
  };
  expect_page(request(port(), "GET", "/no/such/page.html"), 404);
  expect_page(request(port(), "GET", "/stimuli/0123456789abcdef0123456789abcdef.png"), 404);
  expect_page(request(port(), "GET", "/a%00b"), 400);
  const Reply post = request(port(), "POST", "/index.html", "x");
  expect_page(post, 405);
  EXPECT_EQ(post.header("Allow"), "GET, HEAD");
  expect_error(request(port(), "GET", "/api/nothing"), 404);  // programs: JSON
  EXPECT_EQ(request(port(), "GET", "/api/nothing").header("Content-Type"),
            "application/json; charset=utf-8");
}

TEST_F(HttpTest, StrictBodiesMethodsHostAndHead) {
  // Unknown keys and wrong types are 400 on every body (issue #19).
  expect_error(request(port(), "POST", "/api/session", R"({"language":"en","status":"completed"})"),
               400);
  const std::string out = server->output();
  const auto at = out.find("admin secret (shown once, stored hashed): ");
  ASSERT_NE(at, std::string::npos);
  const std::map<std::string, std::string> admin = {
      {"Authorization", "Bearer " + out.substr(at + 42, 48)}};
  const Session s = start_session(port());
  const std::string status_path =
      "/api/admin/participants/" + s.state["participant"].get<std::string>() + "/status";
  expect_error(request(port(), "POST", status_path, R"({"status":"abandoned","x":1})", admin), 400);
  expect_error(request(port(), "POST", status_path, R"({"status":5})", admin), 400);
  expect_error(request(port(), "POST", status_path, R"({"status":"gone"})", admin), 422);
  // Abandoned after a first answer (the front end knows the participant by then): refused in
  // the answer's transaction, and accepted again once active.
  const auto& tasks = s.state["tasks"];
  ASSERT_EQ(answer(s, valid_answer(tasks[0], "trial-abandon-1")).status, 200);
  ASSERT_EQ(request(port(), "POST", status_path, R"({"status":"abandoned"})", admin).status, 200);
  const Reply refused = answer(s, valid_answer(tasks[1], "trial-abandon-2"));
  expect_error(refused, 409);
  EXPECT_NE(refused.body.find("\"abandoned\""), std::string::npos) << refused.body;
  // The order of the checks (docs/formats.md): an abandoned participant's answer gets its 400 or
  // 422 first, and a resent stored answer is 409 abandoned, not 200 duplicate.
  nlohmann::json wrong_task = valid_answer(tasks[1], "trial-abandon-3");
  wrong_task["task"] = tasks[0]["id"];
  const Reply misfit = answer(s, wrong_task);
  expect_error(misfit, 422);
  EXPECT_NE(misfit.body.find("\"wrong_task\""), std::string::npos) << misfit.body;
  nlohmann::json no_position = valid_answer(tasks[1], "trial-abandon-3");
  no_position.erase("position");
  expect_error(answer(s, no_position), 400);
  const Reply resent = answer(s, valid_answer(tasks[0], "trial-abandon-1"));
  expect_error(resent, 409);
  EXPECT_NE(resent.body.find("\"abandoned\""), std::string::npos) << resent.body;
  ASSERT_EQ(request(port(), "POST", status_path, R"({"status":"active"})", admin).status, 200);
  EXPECT_EQ(answer(s, valid_answer(tasks[1], "trial-abandon-2")).status, 200);

  // A wrong method on an existing endpoint: 405 naming the right ones.
  for (const auto& [method, path, allow] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"GET", "/api/answer", "POST"},
           {"PUT", "/api/session", "POST"},
           {"POST", "/api/state", "GET, HEAD"},
           {"DELETE", "/api/health", "GET, HEAD"},
           {"GET", status_path, "POST"}}) {
    const Reply r = request(port(), method, path);
    expect_error(r, 405);
    EXPECT_EQ(r.header("Allow"), allow) << method << " " << path;
  }

  // HTTP/1.1 needs Host; HTTP/1.0 does not.
  EXPECT_EQ(raw_exchange(port(), "GET /api/health HTTP/1.1\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);
  EXPECT_EQ(raw_exchange(port(), "GET /api/health HTTP/1.0\r\n\r\n").rfind("HTTP/1.0 200", 0), 0u);

  // HEAD then GET on one keep-alive connection: the HEAD answer has headers only, so the next
  // bytes are the GET's status line; on every kind of route and error.
  for (const char* target : {"/api/health", "/api/study", "/api/state", "/api/nothing", "/",
                             "/no/such/page", "/api/answer"}) {
    const std::string both = raw_exchange(
        port(), std::string("HEAD ") + target + " HTTP/1.1\r\nHost: x\r\n\r\n" +
                    "GET /api/health HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    const auto end = both.find("\r\n\r\n");
    ASSERT_NE(end, std::string::npos) << target << ": " << both;
    EXPECT_NE(both.find("Content-Length: "), std::string::npos) << target;
    EXPECT_EQ(both.substr(end + 4, 15), "HTTP/1.1 200 OK") << target << ":\n" << both;
  }
}

TEST_F(HttpTest, SlowAndMalformedClientsAreCutOff) {
  const std::string garbage = raw_exchange(port(), "NOT HTTP AT ALL\r\n\r\n");
  EXPECT_EQ(garbage.rfind("HTTP/1.1 400", 0), 0u) << garbage;

  // One byte every 200 ms: the 1.5 s request deadline closes the connection, while the server
  // keeps answering others.
  boost::asio::io_context ioc;
  boost::asio::ip::tcp::socket slow(ioc);
  slow.connect({boost::asio::ip::make_address("127.0.0.1"), port()});
  const std::string trickle =
      "GET /index.html HTTP/1.1\r\nHost: x\r\nX-Pad: "
      "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\r\n\r\n";
  const auto start = std::chrono::steady_clock::now();
  bool closed = false;
  for (std::size_t i = 0; i < trickle.size() && !closed; ++i) {
    boost::system::error_code ec;
    boost::asio::write(slow, boost::asio::buffer(&trickle[i], 1), ec);
    if (ec) closed = true;
    EXPECT_EQ(request(port(), "GET", "/api/health").status, 200);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(6)) break;
    // The server closes its side: a read returns EOF at once.
    if (slow.available(ec) == 0 && !ec) {
      slow.non_blocking(true);
      char c;
      slow.read_some(boost::asio::buffer(&c, 1), ec);
      slow.non_blocking(false);
      if (ec == boost::asio::error::eof || ec == boost::asio::error::connection_reset)
        closed = true;
    }
  }
  EXPECT_TRUE(closed) << "a client that trickles bytes is disconnected";
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(HttpTest, AdminNeedsTheSecret) {
  const std::string out = server->output();
  const auto at = out.find("admin secret (shown once, stored hashed): ");
  ASSERT_NE(at, std::string::npos) << out;
  const std::string secret = out.substr(at + 42, 48);
  expect_error(request(port(), "GET", "/api/admin/summary"), 401);
  expect_error(request(port(), "GET", "/api/admin/summary", "",
                       {{"Authorization", "Bearer " + std::string(48, '0')}}),
               401);
  const Reply r =
      request(port(), "GET", "/api/admin/summary", "", {{"Authorization", "Bearer " + secret}});
  ASSERT_EQ(r.status, 200) << r.body;
  const auto j = nlohmann::json::parse(r.body);
  EXPECT_EQ(j["study"], "fractalization-test");
  const Reply csv =
      request(port(), "GET", "/api/admin/export.csv", "", {{"Authorization", "Bearer " + secret}});
  ASSERT_EQ(csv.status, 200);
  EXPECT_EQ(csv.body.rfind("participant,status,condition,task", 0), 0u);
}

TEST(ServerLimits, ConnectionCap) {
  const fs::path work = temp_dir("cap");
  make_study(work / "study", "columns");
  ServerProcess server(work / "study", work / "db.sqlite", work, {"--max-connections", "3"});
  boost::asio::io_context ioc;
  std::vector<std::unique_ptr<boost::asio::ip::tcp::socket>> idle;
  for (int i = 0; i < 3; ++i) {
    idle.push_back(std::make_unique<boost::asio::ip::tcp::socket>(ioc));
    idle.back()->connect({boost::asio::ip::make_address("127.0.0.1"), server.port});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(request(server.port, "GET", "/api/health").status, 0) << "over the cap: closed";
  idle.clear();  // the slots free up
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(request(server.port, "GET", "/api/health").status, 200);
  EXPECT_EQ(server.stop(SIGTERM), 0);
  fs::remove_all(work);
}

// Under a low open-file limit the cap follows the limit: connections beyond it are closed at
// once (not left hanging), the server does not spin, and it serves again once they go.
TEST(ServerLimits, DescriptorLimitSetsTheCap) {
  const fs::path work = temp_dir("nofile");
  make_study(work / "study", "columns");
  ServerProcess server(work / "study", work / "db.sqlite", work, {},
                       {"/usr/bin/prlimit", "--nofile=64:64", "--"});
  const std::string log = slurp(work / "server.err");
  EXPECT_NE(log.find("open-file limit 64: at most 16 connections (--max-connections 1024)"),
            std::string::npos)
      << log;
  boost::asio::io_context ioc;
  std::vector<std::unique_ptr<boost::asio::ip::tcp::socket>> idle;
  for (int i = 0; i < 40; ++i) {
    idle.push_back(std::make_unique<boost::asio::ip::tcp::socket>(ioc));
    idle.back()->connect({boost::asio::ip::make_address("127.0.0.1"), server.port});
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double cpu_before = server.cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(request(server.port, "GET", "/api/health").status, 0) << "over the cap: closed";
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2))
      << "not left hanging";
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_LT(server.cpu_seconds() - cpu_before, 0.3) << "no busy loop";
  idle.clear();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(request(server.port, "GET", "/api/health").status, 200);
  EXPECT_EQ(server.stop(SIGTERM), 0);
  fs::remove_all(work);
}

TEST(ServerCommandLine, ClearErrorsAndExitCodes) {
  const auto missing_db = run_percept({"export", "--db", "/nonexistent/db.sqlite"});
  EXPECT_EQ(missing_db.exit_code, 1);
  EXPECT_NE(missing_db.err.find("no database at"), std::string::npos) << missing_db.err;
  const auto missing_study = run_percept({"serve", "/nonexistent/study"});
  EXPECT_EQ(missing_study.exit_code, 1);
  EXPECT_NE(missing_study.err.find("no study.json"), std::string::npos) << missing_study.err;
  EXPECT_EQ(run_percept({"export", "--db", "x.sqlite", "--format", "xml"}).exit_code, 2);
  EXPECT_EQ(run_percept({"serve", "/tmp", "--bind", "not-an-address"}).exit_code, 2);
  EXPECT_EQ(run_percept({"serve", "--help"}).exit_code, 0);
}

}  // namespace
}  // namespace percept::test

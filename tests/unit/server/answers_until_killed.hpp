#pragma once
// The load of the SIGKILL durability tests (SQLite and PostgreSQL stores): simulated
// participants start sessions and answer every task while the server is killed with SIGKILL at a
// random moment, once some answers are in.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <mutex>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "study_client.hpp"

namespace percept::test {

struct KillRound {
  int round = 0;
  int clients = 12;
  int max_delay_ms = 400;  // the kill comes up to this long after the 20th acknowledged answer
};

// Runs one round against `server` and kills it. Every trial id that got a 200 is added to
// `confirmed`; returns how many did in this round.
inline int answer_until_killed(ServerProcess& server, const KillRound& k, std::mt19937& rng,
                               std::set<std::string>& confirmed) {
  const unsigned short port = server.port;
  std::mutex mutex;
  std::atomic<bool> stop{false};
  std::atomic<int> acked{0};
  std::vector<std::thread> threads;
  for (int c = 0; c < k.clients; ++c) {
    threads.emplace_back([&, c] {
      int n = 0;
      while (!stop) {
        try {
          const Session s = start_session(port);
          for (const auto& task : s.state["tasks"]) {
            std::string id = "trial-r";
            id.append(std::to_string(k.round)).append("-c").append(std::to_string(c));
            id.append("-").append(std::to_string(n++));
            const Reply r =
                request(port, "POST", "/api/answer", valid_answer(task, id).dump(), s.auth());
            if (r.status == 200) {
              std::lock_guard lock(mutex);
              confirmed.insert(id);
              ++acked;
            } else if (r.status != 0) {
              ADD_FAILURE() << "unexpected " << r.status << ": " << r.body;
              return;
            } else {
              break;  // the server is gone
            }
          }
        } catch (const std::exception&) {
          if (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
      }
    });
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (acked < 20 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(
      std::chrono::milliseconds(std::uniform_int_distribution<>(0, k.max_delay_ms)(rng)));
  EXPECT_EQ(server.stop(SIGKILL), 128 + SIGKILL);
  stop = true;
  for (auto& t : threads) t.join();
  EXPECT_GT(acked.load(), 0) << "round " << k.round;
  return acked;
}

}  // namespace percept::test

#include "percept/server/store.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>

#include "percept/core/companion.hpp"
#include "percept/core/errors.hpp"
#include "percept/server/sqlite_store.hpp"

namespace percept::server {

SubmitOutcome Store::submit(std::int64_t participant, const StoredTrial& trial, bool completes) {
  std::promise<SubmitOutcome> promise;
  auto result = promise.get_future();
  submit_async(participant, trial, completes, [&promise](SubmitOutcome o, std::exception_ptr e) {
    if (e)
      promise.set_exception(e);
    else
      promise.set_value(o);
  });
  return result.get();
}

namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, StoreOpener>& registry() {
  static std::map<std::string, StoreOpener> r;
  return r;
}

// The PostgreSQL store is a module (percept-store-postgresql.so) so that a verb on SQLite never
// maps libpq (docs/architecture.md, "How verbs are loaded"); loaded, it registers its scheme.
void load_store_module(const std::string& scheme) {
  if (scheme != "postgresql") return;
  static std::mutex loading;
  std::lock_guard lock(loading);
  try {
    using Register = void (*)();
    static const auto register_module = reinterpret_cast<Register>(
        companion_symbol("percept-store-postgresql.so", "percept_store_postgresql_register"));
    register_module();
  } catch (const RuntimeError& e) {
    throw RuntimeError(
        std::string("--db postgresql://…: cannot load the PostgreSQL store (it needs "
                    "PostgreSQL's client library, libpq.so.5, installed): ") +
        e.what());
  }
}

}  // namespace

void register_store_scheme(const std::string& scheme, StoreOpener opener) {
  std::lock_guard lock(registry_mutex());
  registry()[scheme] = std::move(opener);
}

std::unique_ptr<Store> open_store(const std::string& location, const StoreOptions& options) {
  const auto colon = location.find("://");
  if (colon != std::string::npos && colon > 0 &&
      location.find_first_not_of("abcdefghijklmnopqrstuvwxyz+", 0) == colon) {
    const std::string given = location.substr(0, colon);
    const std::string scheme = given == "postgres" ? "postgresql" : given;
    const auto registered = [&scheme] {
      std::lock_guard lock(registry_mutex());
      const auto it = registry().find(scheme);
      return it == registry().end() ? StoreOpener() : it->second;
    };
    StoreOpener opener = registered();
    if (!opener) {
      load_store_module(scheme);
      opener = registered();
    }
    if (!opener)
      throw UsageError("--db '" + given +
                       "://…': this percept has no store for that scheme (a file path selects "
                       "SQLite)");
    return opener(location, options);
  }
  return std::make_unique<SqliteStore>(location, options.read_only);
}

std::int64_t now_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

std::string now_iso8601() { return iso8601(now_ms()); }

std::string iso8601(std::int64_t ms) {
  const std::time_t secs = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<int>(ms % 1000));
  return buf;
}

std::string participant_label(std::int64_t id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "P%04lld", static_cast<long long>(id));
  return buf;
}

}  // namespace percept::server

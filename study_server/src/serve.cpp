#include "percept/server/serve.hpp"

#include <fstream>

#include <boost/asio/ip/address.hpp>
#include <iostream>

#include "admin/crypto.hpp"
#include "api/app.hpp"
#include "http/fd_limit.hpp"
#include "http/http_server.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/log.hpp"
#include "percept/server/store.hpp"
#include "percept/server/study.hpp"

namespace percept::server {
namespace fs = std::filesystem;

// PERCEPT_WEB_DIR, else the installed pages next to the binary (<prefix>/share/percept/web;
// this code runs in <prefix>/libexec/percept/percept-server), else the source tree the binary
// was built from.
fs::path default_web_dir() {
  if (const char* env = std::getenv("PERCEPT_WEB_DIR")) return env;
  std::error_code no_exe;
  const fs::path exe = fs::read_symlink("/proc/self/exe", no_exe);
  if (!no_exe) {
    const fs::path bin = exe.parent_path();
    for (const fs::path& prefix : {bin.parent_path(), bin.parent_path().parent_path()}) {
      const fs::path installed = prefix / "share/percept/web";
      if (fs::exists(installed / "index.html")) return installed;
    }
  }
  return PERCEPT_DEFAULT_WEB_DIR;
}

namespace {

// The admin secret is made at the first start (or by --rotate-admin-secret, which replaces it),
// shown once and stored only as its SHA-256. Front ends starting together agree on one: only
// the one whose secret was stored prints it.
std::string admin_secret_hash(Store& db, bool rotate) {
  if (!rotate)
    if (auto hash = db.meta("admin_secret_sha256")) return *hash;
  const std::string secret = crypto::random_hex(24);
  const std::string hash = crypto::sha256_hex(secret);
  if (rotate) {
    db.set_meta("admin_secret_sha256", hash);
    std::cout << "new admin secret (the old one no longer works; shown once, stored hashed): "
              << secret << std::endl;
    return hash;
  }
  const std::string stored = db.meta_or_set("admin_secret_sha256", hash);
  if (stored == hash)
    std::cout << "admin secret (shown once, stored hashed): " << secret << std::endl;
  return stored;
}

}  // namespace

void serve(const ServeOptions& options, const std::function<void(unsigned short)>& on_listening) {
  boost::system::error_code bad_address;
  boost::asio::ip::make_address(options.bind, bad_address);  // refuse before touching the db
  if (bad_address) throw UsageError("'" + options.bind + "' is not an IP address to bind");
  const Study study = load_study(options.study_dir);
  if (study.contact_is_placeholder && !options.allow_placeholder_contact)
    throw ConfigError((options.study_dir / "study.json").string() +
                      ": texts.contact still holds the template's " + contact_placeholder +
                      ": write how participants reach the researchers (for a local trial run, "
                      "--allow-placeholder-contact serves it anyway)");
  if (study.contact_is_placeholder)
    log::warn("texts.contact still holds " + std::string(contact_placeholder) +
              " (--allow-placeholder-contact): not for real participants");
  const fs::path web = options.web_dir.empty() ? default_web_dir() : options.web_dir;
  if (!fs::exists(web / "index.html"))
    throw RuntimeError("no participant pages in " + web.string() + " (index.html is missing)");
  const std::unique_ptr<Store> db = open_store(options.db);
  const std::string admin_hash = admin_secret_hash(*db, options.rotate_admin_secret);
  App app(study, *db, web, admin_hash);

  http::ServerLimits limits;
  limits.threads = options.threads;
  limits.max_connections = http::connection_cap(options.max_connections);
  limits.body_limit = options.body_limit;
  limits.read_timeout = options.read_timeout;
  http::HttpServer server(options.bind, options.port, limits,
                          [&app](std::shared_ptr<const http::Request> req, http::Reply reply) {
                            app.handle(std::move(req), std::move(reply));
                          });
  if (!options.port_file.empty()) {
    const fs::path tmp = options.port_file.string() + ".tmp";
    std::ofstream(tmp) << server.port() << '\n';
    fs::rename(tmp, options.port_file);  // atomic: a reader sees the whole number or nothing
  }
  if (on_listening) on_listening(server.port());
  server.run();
  log::info("stopped; the database is closed cleanly");
}

}  // namespace percept::server

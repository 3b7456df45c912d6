#include "message.hpp"

namespace percept::server::http {

StringResponse json_response(const Request& req, bhttp::status status, const nlohmann::json& body) {
  StringResponse res{status, req.version()};
  res.set(bhttp::field::content_type, "application/json; charset=utf-8");
  res.set(bhttp::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  res.keep_alive(req.keep_alive());
  res.body() = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  res.prepare_payload();
  return res;
}

StringResponse error_response(const Request& req, bhttp::status status, const std::string& code,
                              const std::string& message) {
  return json_response(req, status, {{"error", code}, {"message", message}});
}

}  // namespace percept::server::http

#include "static_files.hpp"

#include <sys/stat.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>

namespace percept::server::http {
namespace fs = std::filesystem;

namespace {
// The most bytes one 206 carries: an open range ("bytes=0-") on a big video is answered in
// pieces, which browsers then ask for one after the other.
constexpr std::uint64_t max_range_chunk = 8u << 20;

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::optional<std::uint64_t> parse_number(std::string_view s) {
  if (s.empty() || s.size() > 19) return std::nullopt;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}
}  // namespace

std::optional<std::string> decode_path(std::string_view target) {
  const auto query = target.find_first_of("?#");
  if (query != std::string_view::npos) target = target.substr(0, query);
  std::string out;
  out.reserve(target.size());
  for (std::size_t i = 0; i < target.size(); ++i) {
    char c = target[i];
    if (c == '%') {
      if (i + 2 >= target.size()) return std::nullopt;
      const int hi = hex_value(target[i + 1]), lo = hex_value(target[i + 2]);
      if (hi < 0 || lo < 0) return std::nullopt;
      c = static_cast<char>(hi * 16 + lo);
      i += 2;
    }
    if (c == '\0') return std::nullopt;
    out.push_back(c);
  }
  return out;
}

std::optional<fs::path> resolve_inside(const fs::path& root, std::string_view relative) {
  fs::path joined = root;
  std::size_t start = 0;
  while (start <= relative.size()) {
    const auto slash = relative.find('/', start);
    const auto end = slash == std::string_view::npos ? relative.size() : slash;
    const std::string_view part = relative.substr(start, end - start);
    if (part == "." || part == ".." || part.find('\\') != std::string_view::npos ||
        part.find('\0') != std::string_view::npos)
      return std::nullopt;
    if (!part.empty()) joined /= std::string(part);
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  std::error_code ec;
  const fs::path real = fs::canonical(joined, ec);  // resolves symlinks
  if (ec) return std::nullopt;
  const auto r = real.native(), base = root.native();
  if (r.size() <= base.size() || r.compare(0, base.size(), base) != 0 || r[base.size()] != '/')
    return std::nullopt;
  if (!fs::is_regular_file(real, ec)) return std::nullopt;
  return real;
}

std::string mime_type(const fs::path& file) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".txt", "text/plain; charset=utf-8"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".jpeg", "image/jpeg"},
      {".gif", "image/gif"},
      {".webp", "image/webp"},
      {".ico", "image/x-icon"},
      {".mp4", "video/mp4"},
      {".webm", "video/webm"},
      {".woff2", "font/woff2"},
      {".map", "application/json"},
  };
  std::string ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto it = types.find(ext);
  return it == types.end() ? "application/octet-stream" : it->second;
}

std::optional<ByteRange> parse_range(std::string_view header, std::uint64_t size) {
  constexpr std::string_view unit = "bytes=";
  if (header.substr(0, unit.size()) != unit) return std::nullopt;
  const std::string_view spec = header.substr(unit.size());
  if (spec.find(',') != std::string_view::npos) return std::nullopt;  // one range only
  const auto dash = spec.find('-');
  if (dash == std::string_view::npos || size == 0) return std::nullopt;
  const std::string_view a = spec.substr(0, dash), b = spec.substr(dash + 1);
  ByteRange r;
  if (a.empty()) {  // suffix: the last n bytes
    const auto n = parse_number(b);
    if (!n || *n == 0) return std::nullopt;
    r.first = *n >= size ? 0 : size - *n;
    r.last = size - 1;
    return r;
  }
  const auto first = parse_number(a);
  if (!first || *first >= size) return std::nullopt;
  r.first = *first;
  if (b.empty()) {
    r.last = size - 1;
  } else {
    const auto last = parse_number(b);
    if (!last || *last < *first) return std::nullopt;
    r.last = std::min(*last, size - 1);
  }
  return r;
}

Response serve_file(const Request& req, const fs::path& file, const std::string& cache_control) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0)
    return error_response(req, bhttp::status::not_found, "not_found", "No such file.");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  char etag_buf[64];
  std::snprintf(etag_buf, sizeof etag_buf, "\"%llx-%llx\"", static_cast<unsigned long long>(size),
                static_cast<unsigned long long>(st.st_mtim.tv_sec) * 1000000000ull +
                    static_cast<unsigned long long>(st.st_mtim.tv_nsec));
  const std::string etag = etag_buf;
  const std::string type = mime_type(file);

  const auto common = [&](auto& res) {
    res.set(bhttp::field::content_type, type);
    res.set(bhttp::field::etag, etag);
    res.set(bhttp::field::cache_control, cache_control);
    res.set(bhttp::field::accept_ranges, "bytes");
    res.set("X-Content-Type-Options", "nosniff");
    res.keep_alive(req.keep_alive());
  };

  const auto inm = req[bhttp::field::if_none_match];
  if (!inm.empty() && (inm == "*" || inm.find(etag) != boost::beast::string_view::npos)) {
    StringResponse res{bhttp::status::not_modified, req.version()};
    common(res);
    res.erase(bhttp::field::content_type);
    return res;
  }

  const auto range_header = req[bhttp::field::range];
  const auto if_range = req[bhttp::field::if_range];
  if (!range_header.empty() && (if_range.empty() || if_range == etag)) {
    const auto range =
        parse_range(std::string_view(range_header.data(), range_header.size()), size);
    if (!range) {
      StringResponse res = error_response(req, bhttp::status::range_not_satisfiable, "bad_range",
                                          "The Range header cannot be satisfied.");
      res.set(bhttp::field::content_range, "bytes */" + std::to_string(size));
      return res;
    }
    const std::uint64_t length = std::min(range->last - range->first + 1, max_range_chunk);
    StringResponse res{bhttp::status::partial_content, req.version()};
    common(res);
    res.set(bhttp::field::content_range, "bytes " + std::to_string(range->first) + "-" +
                                             std::to_string(range->first + length - 1) + "/" +
                                             std::to_string(size));
    if (req.method() != bhttp::verb::head) {
      std::ifstream in(file, std::ios::binary);
      in.seekg(static_cast<std::streamoff>(range->first));
      res.body().resize(length);
      in.read(res.body().data(), static_cast<std::streamsize>(length));
      if (static_cast<std::uint64_t>(in.gcount()) != length)
        return error_response(req, bhttp::status::internal_server_error, "read_failed",
                              "The file could not be read.");
      res.prepare_payload();
    } else {
      res.content_length(length);
    }
    return res;
  }

  if (req.method() == bhttp::verb::head) {
    StringResponse res{bhttp::status::ok, req.version()};
    common(res);
    res.content_length(size);
    return res;
  }
  boost::beast::error_code ec;
  bhttp::file_body::value_type body;
  body.open(file.c_str(), boost::beast::file_mode::scan, ec);
  if (ec) return error_response(req, bhttp::status::not_found, "not_found", "No such file.");
  FileResponse res{std::piecewise_construct, std::make_tuple(std::move(body)),
                   std::make_tuple(bhttp::status::ok, req.version())};
  common(res);
  res.prepare_payload();
  return res;
}

}  // namespace percept::server::http

#pragma once
// Files served from a folder: MIME types, ETag / If-None-Match, Range (206), and no way out of
// the folder (.., %2e%2e, absolute paths, NUL bytes, symlinks that lead outside).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "message.hpp"

namespace percept::server::http {

// Percent-decodes a URL path; nullopt for malformed escapes or NUL bytes.
std::optional<std::string> decode_path(std::string_view target);

// The file under `root` that `relative` (decoded, '/'-separated) names, or nullopt when it would
// leave `root` or is not a regular file. `root` must be canonical.
std::optional<std::filesystem::path> resolve_inside(const std::filesystem::path& root,
                                                    std::string_view relative);

std::string mime_type(const std::filesystem::path& file);

struct ByteRange {
  std::uint64_t first = 0, last = 0;  // inclusive
};
// Parses a single "bytes=a-b" / "bytes=a-" / "bytes=-n" range against a size; nullopt when it
// is malformed, multi-range or unsatisfiable.
std::optional<ByteRange> parse_range(std::string_view header, std::uint64_t size);

// Serves `file` for `req` (GET or HEAD); `cache_control` is the header to send.
Response serve_file(const Request& req, const std::filesystem::path& file,
                    const std::string& cache_control);

}  // namespace percept::server::http

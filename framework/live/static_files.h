// Which file an HTTP GET of the live server may serve: only regular files inside one directory.
// Refused: a path that does not decode (bad percent escapes, NUL), any "." or ".." segment or
// backslash, in its raw or percent-decoded form (403); anything that resolves, through symbolic
// links too, outside the directory (403); directories (no listing) and missing files (404).
#pragma once

#include <string>

namespace cohort::live {

struct StaticFile {
  int status = 404;          ///< 200 when `path` may be served, else 400, 403 or 404
  std::string path;          ///< the resolved file (status 200)
  std::string content_type;  ///< from the extension (status 200)
};

/// Resolves `resource` (the request target, e.g. "/index.html?x=1") against the directory
/// `root` ("" serves nothing). "/" is "/index.html".
StaticFile resolve_static(const std::string& root, const std::string& resource);

/// Percent-decodes `in` into `out`; false on a malformed escape or a decoded NUL.
bool percent_decode(const std::string& in, std::string& out);

}  // namespace cohort::live

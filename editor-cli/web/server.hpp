#pragma once
// The HTTP server of `routegraph edit` (cpp-httplib): the embedded page and the JSON API of
// docs/editor.md over one EditSession, every request checked against the run's token.
#include <functional>
#include <optional>
#include <string>

#include "web/layers.hpp"
#include "web/session.hpp"

namespace routegraph::cli::web {

struct ServerOptions {
  std::string listen = "127.0.0.1";  ///< address to bind (--listen)
  int port = 0;                      ///< 0: any free port
  Backdrop backdrop;                 ///< --map or --background
  std::optional<Json> trace;         ///< --trace, read
};

/// Binds, prints the one line "serving http://HOST:PORT/?token=TOKEN" on stdout, calls
/// `ready(url)` (opens a browser unless --no-browser) and serves until POST /api/quit, SIGINT
/// or SIGTERM. Throws Error if the address cannot be bound.
///
/// Defined in the module routegraph-web.so (server.cpp), not in the executable: cpp-httplib
/// brings OpenSSL and Brotli, and loading them was a third of every command's start-up
/// (docs/performance.md). The executable calls it through serve_from_module().
void serve(EditSession& session, const ServerOptions& options, const std::function<void(const std::string&)>& ready);

/// Loads routegraph-web.so once: next to the executable (the build tree), else in
/// ../LIBDIR/routegraph/ beside the installed executable. Throws Error naming what was tried
/// if neither loads.
void load_server_module();

/// serve() from the module (load_server_module() first).
void serve_from_module(EditSession& session, const ServerOptions& options,
                       const std::function<void(const std::string&)>& ready);

/// A fresh random token: 32 hex digits from std::random_device.
std::string random_token();

}  // namespace routegraph::cli::web

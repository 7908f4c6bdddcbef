// Loads routegraph-web.so, the web editor's HTTP server (server.cpp), when `routegraph edit`
// needs it, so that no other command loads cpp-httplib and the TLS and compression libraries
// it links (3.4 of the 10.5 ms that every command spent starting, docs/performance.md).
#include <dlfcn.h>

#include <filesystem>
#include <vector>

#include "routegraph/error.hpp"
#include "web/server.hpp"

namespace routegraph::cli::web {
namespace {

using ServeFunction = void (*)(EditSession&, const ServerOptions&, const std::function<void(const std::string&)>&);
ServeFunction g_serve = nullptr;

}  // namespace

void load_server_module() {
  if (g_serve) return;
  constexpr const char* kName = "routegraph-web.so";
  std::vector<std::filesystem::path> candidates;
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    candidates.push_back(executable.parent_path() / kName);
    candidates.push_back(executable.parent_path().parent_path() / ROUTEGRAPH_WEB_MODULE_RELDIR / kName);
  }
  std::string tried;
  for (const auto& path : candidates) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    const char* why = handle ? nullptr : dlerror();
    if (handle) {
      if (auto* serve = reinterpret_cast<ServeFunction>(dlsym(handle, "routegraph_web_serve"))) {
        g_serve = serve;
        return;
      }
      why = "no routegraph_web_serve in it";
    }
    tried += (tried.empty() ? "" : "; ") + std::string(why ? why : path.string());
  }
  throw Error("the web editor's module " + std::string(kName) + " is missing or unusable (" +
              (tried.empty() ? "no executable path" : tried) + "): reinstall routegraph");
}

void serve_from_module(EditSession& session, const ServerOptions& options,
                       const std::function<void(const std::string&)>& ready) {
  load_server_module();
  g_serve(session, options, ready);
}

}  // namespace routegraph::cli::web

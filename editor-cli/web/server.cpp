#include "web/server.hpp"

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <mutex>
#include <random>
#include <thread>

#include "web/assets.hpp"

namespace routegraph::cli::web {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int) { g_stop_signal = 1; }

// Restores the previous SIGINT/SIGTERM handlers when serving ends.
class StopSignals {
 public:
  StopSignals() : int_(std::signal(SIGINT, on_stop_signal)), term_(std::signal(SIGTERM, on_stop_signal)) {}
  ~StopSignals() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  void (*int_)(int);
  void (*term_)(int);
};

std::string dump(const Json& json) { return json.dump(-1, ' ', false, Json::error_handler_t::replace); }

void reply(httplib::Response& response, int status, const Json& json) {
  response.status = status;
  // Not plain "application/json": cpp-httplib would then brotli-compress the answer, which costs
  // seconds for a campus's graph and buys nothing on the loopback.
  response.set_content(dump(json), "application/json; charset=utf-8");
}

bool same(const std::string& a, const std::string& b) {  // no early exit on the first difference
  if (a.size() != b.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < a.size(); ++i) difference |= static_cast<unsigned char>(a[i] ^ b[i]);
  return difference == 0;
}

bool authorised(const httplib::Request& request, const std::string& token) {
  if (request.has_param("token") && same(request.get_param_value("token"), token)) return true;
  const std::string header = request.get_header_value("Authorization");
  const std::string bearer = "Bearer ";
  return header.rfind(bearer, 0) == 0 && same(header.substr(bearer.size()), token);
}

// The request body as a JSON object; an empty body is {}. nullopt (and a 400 reply) otherwise.
std::optional<Json> body_object(const httplib::Request& request, httplib::Response& response) {
  if (request.body.empty()) return Json::object();
  Json body = Json::parse(request.body, nullptr, false);
  if (body.is_discarded() || !body.is_object()) {
    reply(response, 400, {{"error", "the request body is not a JSON object"}});
    return std::nullopt;
  }
  return body;
}

Json counts(const EditSession& session) {
  return Json{{"errors", session.errors()}, {"warnings", session.warnings()}};
}

Json point(const model::Vec2& p) { return Json::array({p.x(), p.y()}); }
Json text_or_null(const std::optional<std::string>& text) { return text ? Json(*text) : Json(); }
Json number_or_null(const std::optional<double>& value) { return value ? Json(*value) : Json(); }

Json graph_json(const model::Graph& graph) {
  Json nodes = Json::array(), corridors = Json::array();
  for (const model::Node& n : graph.nodes)
    nodes.push_back({{"id", n.id}, {"x", n.position.x()}, {"y", n.position.y()}, {"name", text_or_null(n.name)},
                     {"level", text_or_null(n.level)}});
  for (const model::Corridor& c : graph.corridors) {
    Json geometry = Json::array();
    for (const model::Vec2& p : c.geometry) geometry.push_back(point(p));
    corridors.push_back({{"id", c.id},
                         {"from", c.from},
                         {"to", c.to},
                         {"width", number_or_null(c.width)},
                         {"oneway", c.oneway},
                         {"geometry", geometry},
                         {"name", text_or_null(c.name)},
                         {"length", number_or_null(c.measured_length)}});
  }
  return Json{{"name", graph.name}, {"nodes", nodes}, {"corridors", corridors}};
}

class Api {
 public:
  Api(EditSession& session, const ServerOptions& options, std::string token)
      : session_(session), options_(options), token_(std::move(token)) {}

  void install(httplib::Server& server) {
    server.set_pre_routing_handler([this](const httplib::Request& request, httplib::Response& response) {
      if (authorised(request, token_)) return httplib::Server::HandlerResponse::Unhandled;
      reply(response, 401, {{"error", "missing or wrong token (query ?token=... or header Authorization: Bearer ...)"}});
      return httplib::Server::HandlerResponse::Handled;
    });
    server.Get("/", [this](const httplib::Request&, httplib::Response& response) { page(response); });
    server.Get(R"(/static/(.+))", [](const httplib::Request& request, httplib::Response& response) {
      for (const Asset& asset : embedded_assets())
        if (asset.name == request.matches[1].str()) {
          response.set_content(std::string(asset.bytes), std::string(asset.content_type));
          return;
        }
      reply(response, 404, {{"error", "no such file"}});
    });
    get(server, "/api/session", [this](httplib::Response& r) { reply(r, 200, session_json()); });
    get(server, "/api/graph", [this](httplib::Response& r) { reply(r, 200, graph_json(session_.graph())); });
    get(server, "/api/validation", [this](httplib::Response& r) { reply(r, 200, session_.validation()); });
    get(server, "/api/localizability",
        [this](httplib::Response& r) { reply(r, 200, localizability_json(session_.graph())); });
    get(server, "/api/map", [this](httplib::Response& r) { reply(r, 200, options_.backdrop.description); });
    get(server, "/api/map/data", [this](httplib::Response& r) {
      r.set_content(options_.backdrop.bytes, options_.backdrop.content_type);
    });
    get(server, "/api/trace", [this](httplib::Response& r) {
      if (options_.trace) reply(r, 200, *options_.trace);
      else reply(r, 404, {{"error", "no trace (start with --trace TRACE.csv)"}});
    });
    post(server, "/api/edit", [this](const Json& body, httplib::Response& r) {
      try {
        session_.apply(body);
        reply(r, 200, counts(session_));
      } catch (const EditError& e) {
        reply(r, 422, {{"error", e.what()}});
      }
    });
    post(server, "/api/undo", [this](const Json&, httplib::Response& r) {
      if (session_.undo()) reply(r, 200, counts(session_));
      else reply(r, 409, {{"error", "nothing to undo"}});
    });
    post(server, "/api/redo", [this](const Json&, httplib::Response& r) {
      if (session_.redo()) reply(r, 200, counts(session_));
      else reply(r, 409, {{"error", "nothing to redo"}});
    });
    post(server, "/api/save", [this](const Json& body, httplib::Response& r) { save(body, r); });
    post(server, "/api/recovery", [this](const Json& body, httplib::Response& r) { recovery(body, r); });
    post(server, "/api/quit", [](const Json&, httplib::Response& r) {
      reply(r, 200, {{"quit", true}});
      g_stop_signal = 1;  // the watcher in serve() stops the server once this reply is out
    });
  }

 private:
  using Getter = std::function<void(httplib::Response&)>;
  using Poster = std::function<void(const Json&, httplib::Response&)>;

  // Every handler holds the session lock: httplib serves requests on a thread pool.
  void get(httplib::Server& server, const char* path, Getter handler) {
    server.Get(path, [this, handler](const httplib::Request&, httplib::Response& response) {
      const std::lock_guard lock(mutex_);
      handler(response);
    });
  }
  void post(httplib::Server& server, const char* path, Poster handler) {
    server.Post(path, [this, handler](const httplib::Request& request, httplib::Response& response) {
      const auto body = body_object(request, response);
      if (!body) return;
      const std::lock_guard lock(mutex_);
      try {
        handler(*body, response);
      } catch (const std::exception& e) {  // a failed write, an unreadable recovery file
        reply(response, 500, {{"error", e.what()}});
      }
    });
  }

  void page(httplib::Response& response) const {
    for (const Asset& asset : embedded_assets())
      if (asset.name == "index.html") {
        std::string html(asset.bytes);
        const std::string marker = "{{TOKEN}}";
        for (std::size_t at; (at = html.find(marker)) != std::string::npos;) html.replace(at, marker.size(), token_);
        response.set_content(html, std::string(asset.content_type));
      }
  }

  Json session_json() const {
    Json json = counts(session_);
    json["graph"] = session_.path().string();
    json["dirty"] = session_.dirty();
    json["undo"] = session_.undo_depth();
    json["redo"] = session_.redo_depth();
    json["validation_ms"] = session_.validation_ms();
    json["validation_cpu_ms"] = session_.validation_cpu_ms();
    json["document_ms"] = session_.document_ms();
    json["recovery"] = session_.has_recovery() ? Json(session_.recovery_path().string()) : Json();
    json["trace"] = options_.trace.has_value();
    json["backdrop"] = options_.backdrop.description.at("kind");
    return json;
  }

  void save(const Json& body, httplib::Response& response) {
    const bool force = body.contains("force") && body.at("force").is_boolean() && body.at("force").get<bool>();
    if (session_.errors() > 0 && !force) {
      Json refusal = counts(session_);
      refusal["error"] = "not saving " + session_.path().string() + ": the graph has " +
                         counted(session_.errors(), "error-level issue") + " ({\"force\": true} saves it anyway)";
      reply(response, 409, refusal);
      return;
    }
    session_.save();
    Json saved = counts(session_);
    saved["saved"] = session_.path().string();
    reply(response, 200, saved);
  }

  void recovery(const Json& body, httplib::Response& response) {
    const std::string action = body.value("action", "");
    try {
      if (action == "restore") session_.restore_recovery();
      else if (action == "discard") session_.discard_recovery();
      else return reply(response, 422, {{"error", "recovery: \"action\" must be \"restore\" or \"discard\""}});
      reply(response, 200, counts(session_));
    } catch (const EditError& e) {
      reply(response, 422, {{"error", e.what()}});
    }
  }

  EditSession& session_;
  const ServerOptions& options_;
  std::string token_;
  std::mutex mutex_;
};

}  // namespace

std::string random_token() {
  std::random_device device;
  static const char kHex[] = "0123456789abcdef";
  std::string token;
  for (int i = 0; i < 4; ++i) {
    std::uint32_t word = device();
    for (int k = 0; k < 8; ++k, word >>= 4) token.push_back(kHex[word & 0xf]);
  }
  return token;
}

void serve(EditSession& session, const ServerOptions& options, const std::function<void(const std::string&)>& ready) {
  httplib::Server server;
  server.set_keep_alive_timeout(1);  // a browser's idle connection must not hold up stopping
  const std::string token = random_token();
  Api api(session, options, token);
  api.install(server);

  const int port = options.port == 0 ? server.bind_to_any_port(options.listen)
                                     : (server.bind_to_port(options.listen, options.port) ? options.port : -1);
  if (port < 0)
    throw routegraph::Error("cannot listen on " + options.listen + ":" + std::to_string(options.port) +
                            " (in use, or not an address of this machine)");
  const std::string host = options.listen.find(':') != std::string::npos ? "[" + options.listen + "]" : options.listen;
  const std::string url = "http://" + host + ":" + std::to_string(port) + "/?token=" + token;
  g_stop_signal = 0;
  const StopSignals signals;  // before the line: a script may send SIGINT as soon as it reads it
  std::cout << "serving " << url << std::endl;  // the one line scripts wait for
  ready(url);

  std::atomic<bool> done{false};
  std::thread watcher([&] {  // turns Ctrl-C into a clean stop (httplib's stop is not signal-safe)
    while (!done) {
      if (g_stop_signal) server.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  server.listen_after_bind();
  done = true;
  watcher.join();
}

}  // namespace routegraph::cli::web

// The module's one entry point, looked up by name (module.cpp).
extern "C" __attribute__((visibility("default"))) void routegraph_web_serve(
    routegraph::cli::web::EditSession& session, const routegraph::cli::web::ServerOptions& options,
    const std::function<void(const std::string&)>& ready) {
  routegraph::cli::web::serve(session, options, ready);
}

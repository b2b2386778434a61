#pragma once
// `slender view`'s loopback server (cpp-httplib) and the page it serves (docs/viewer.md). The API
// itself, without a socket, is net::ViewerApi.
#include <functional>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "slender/net/viewer_api.hpp"

namespace slender::viewer {

/// Whether the build bundled the page (three.js from node_modules); without, the page says so.
bool page_is_bundled();
/// The bundled script and the page's HTML (apps/viewer/web/index.html), embedded at build time.
const std::string& page_script();
const std::string& page_html();

/// The page with its script inlined. `data`: null for the live page, which asks the server; else
/// the robot, scene and plan it shows without a server (the mission's index.html), inlined too.
std::string page(const nlohmann::json& data = nullptr);

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8024;  ///< 0: any free port
  bool allow_remote = false;
};

/// Whether `host` is a loopback address (127.x.x.x, ::1, localhost).
bool is_loopback(const std::string& host);

/// Serves `api` and the page until SIGINT or SIGTERM; `on_listening(url)` once bound.
/// @throws InvalidArgument for a host that is not loopback without allow_remote, or a port that
///         cannot be bound.
void serve(const net::ViewerApi& api, const ServerOptions& options, const std::function<void(const std::string&)>& on_listening);

}  // namespace slender::viewer

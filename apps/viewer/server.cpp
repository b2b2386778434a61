#include "server.hpp"

#include <algorithm>
#include <csignal>
#include <memory>
#include <pthread.h>
#include <thread>

#include <fmt/format.h>
#include <httplib.h>

#include "slender/core/error.hpp"

namespace slender::viewer {

namespace {

void replace(std::string& text, const std::string& marker, const std::string& with) {
  const auto at = text.find(marker);
  if (at != std::string::npos) text.replace(at, marker.size(), with);
}

// JSON inside a <script>: "</" would end it.
std::string script_safe(std::string json) {
  for (size_t at = 0; (at = json.find("</", at)) != std::string::npos; at += 3) json.replace(at, 2, "<\\/");
  return json;
}

// Sends `body` with a known length through a content provider: cpp-httplib then sends it as it
// is. Set as plain content it would be brotli-compressed at quality 11 for a browser that accepts
// it, which takes seconds for the page's half-megabyte script (and for a plan's shapes).
void send(httplib::Response& res, std::string body, const char* content_type) {
  auto data = std::make_shared<std::string>(std::move(body));
  res.set_content_provider(data->size(), content_type, [data](size_t offset, size_t length, httplib::DataSink& sink) {
    sink.write(data->data() + offset, std::min(length, data->size() - offset));
    return true;
  });
}

}  // namespace

std::string page(const nlohmann::json& data) {
  std::string html = page_html();
  replace(html, "<!--SLENDER_DATA-->",
          data.is_null() ? std::string() : "<script>window.SLENDER_DATA = " + script_safe(data.dump()) + ";</script>");
  replace(html, "<!--SLENDER_SCRIPT-->",
          page_is_bundled() ? "<script>" + page_script() + "</script>"
                            : "<p id=\"not-bundled\">This build of slender has no 3D view: its page was not bundled "
                              "(no node or no apps/viewer/node_modules at build time; run scripts/install-deps.sh and "
                              "build again). The JSON API under /api/ works (docs/viewer.md).</p>");
  return html;
}

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

void serve(const net::ViewerApi& api, const ServerOptions& options,
           const std::function<void(const std::string&)>& on_listening) {
  if (!options.allow_remote && !is_loopback(options.host))
    throw InvalidArgument(fmt::format("--listen {}: not a loopback address; the viewer serves other machines only "
                                      "with --allow-remote",
                                      options.host));
  httplib::Server server;
  server.set_payload_max_length(64u << 20);  // a plan of a long insertion is a few MB
  const std::string index = page();
  server.Get("/", [&index](const httplib::Request&, httplib::Response& res) {
    send(res, index, "text/html; charset=utf-8");
  });
  server.Get("/favicon.ico", [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
  auto api_handler = [&api](const httplib::Request& req, httplib::Response& res) {
    const auto r = api.handle(req.method, req.path, "", req.body);
    res.status = r.status;
    send(res, r.body.dump(), "application/json");
  };
  server.Get(R"(/api/.*)", api_handler);
  server.Post(R"(/api/.*)", api_handler);
  server.Put(R"(/api/.*)", api_handler);
  server.Delete(R"(/api/.*)", api_handler);
  server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    res.status = 500;
    res.set_content(R"({"error":"internal error","field":"body"})", "application/json");
  });
  int port = options.port;
  if (port == 0) {
    port = server.bind_to_any_port(options.host);
    if (port < 0) throw InvalidArgument(fmt::format("--listen {}:0: no free port", options.host));
  } else if (!server.bind_to_port(options.host, port)) {
    throw InvalidArgument(fmt::format("--listen {}:{}: cannot listen there (in use?)", options.host, port));
  }
  // SIGINT and SIGTERM stop the server: blocked here (the server's threads inherit the mask),
  // waited for by one thread that stops it.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread stopper([&server, signals] {
    int received = 0;
    sigwait(&signals, &received);
    server.stop();
  });
  const std::string host = options.host.find(':') != std::string::npos ? "[" + options.host + "]" : options.host;
  on_listening(fmt::format("http://{}:{}/", host, port));
  server.listen_after_bind();
  // Stopped other than by a signal: wake the stopper.
  if (stopper.joinable()) {
    pthread_kill(stopper.native_handle(), SIGTERM);
    stopper.join();
  }
}

}  // namespace slender::viewer

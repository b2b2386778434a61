// slender view: the 3D viewer in the browser — a loopback HTTP server with the page and its JSON API
// (docs/viewer.md), backed by the same library calls as the other commands.
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/error.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/net/viewer_api.hpp"
#include "slender/planning/setup.hpp"
#include "slender/planning/work_site.hpp"
#if SLENDER_HAS_VIEWER
#include "server.hpp"
#endif

namespace slender::cli {

namespace {

struct ViewOptions {
  std::string robot_path;
  std::string scene_path;
  std::string plan_path;
  std::string listen = "127.0.0.1:8024";
  bool allow_remote = false;
};

int view(const ViewOptions& o, std::ostream& out, std::ostream& err) {
#if SLENDER_HAS_VIEWER
  const auto colon = o.listen.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == o.listen.size())
    throw InvalidArgument(fmt::format("--listen {}: expected HOST:PORT, e.g. 127.0.0.1:8024 (port 0: any free one)", o.listen));
  viewer::ServerOptions server;
  server.host = o.listen.substr(0, colon);
  if (server.host.size() > 2 && server.host.front() == '[' && server.host.back() == ']')
    server.host = server.host.substr(1, server.host.size() - 2);
  const std::string port = o.listen.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 || std::stoi(port) > 65535)
    throw InvalidArgument(fmt::format("--listen {}: the port '{}' is not a number from 0 to 65535", o.listen, port));
  server.port = std::stoi(port);
  server.allow_remote = o.allow_remote;
  auto model = load_model(RobotOptions{o.robot_path, false});
  auto scene = io::load_scene(o.scene_path.empty() ? io::default_scene_path() : o.scene_path);
  nlohmann::json plan = nullptr;
  if (!o.plan_path.empty()) {
    std::ifstream in(o.plan_path);
    if (!in) throw ParseError(o.plan_path, 0, "", "cannot open the plan");
    plan = io::parse_json(in, o.plan_path);
  }
  net::ViewerApi api(model, scene, plan, o.plan_path);
  // A plan that is not one fails now, not in the browser.
  if (!plan.is_null()) api.plan_frames(plan, o.plan_path);
  // The repair patch is placed from the work site, the body at full insertion (kinematic, as
  // `slender reach` does it): a robot or scene the planner cannot take gets the view without it.
  try {
    planning::InsertionOptions options;
    options.with_statics = false;
    const auto setup = planning::make_planning(std::move(model), std::move(scene), std::nullopt, options);
    const auto insertion = setup->planner->insert();
    if (insertion.is_complete()) {
      planning::PatchOptions patch;
      patch.offset = setup->scene.repair_patch.circumferential_offset;
      api.set_work_site(planning::work_site(*setup->planner, insertion), patch);
    } else {
      err << "slender: warning: the repair patch is not drawn: the insertion to the work site is not complete ("
          << insertion.message << ")\n";
    }
  } catch (const Error& e) {
    err << "slender: warning: the repair patch is not drawn: " << e.what() << "\n";
  }
  if (!viewer::page_is_bundled())
    err << "slender: warning: this build has no 3D page (not bundled: no node_modules at build time); the JSON API "
           "works\n";
  viewer::serve(api, server, [&out, &o](const std::string& url) {
    out << "slender view: serving " << url << (o.allow_remote ? "" : " (loopback only)") << "; Ctrl-C stops it"
        << std::endl;
  });
  return kExitDone;
#else
  (void)o;
  (void)out;
  (void)err;
  throw InvalidArgument("view: this slender was built without the viewer (-DSLENDER_VIEWER=OFF)");
#endif
}

}  // namespace

void register_view_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<ViewOptions>();
  auto* cmd = app.add_subcommand(
      "view", "The 3D viewer in the browser: serves a page and its JSON API (docs/viewer.md) on loopback until "
              "Ctrl-C — the arm's disks and cables coloured by tension, the scene, a slider per section calling "
              "the inverse statics, a plan played back");
  cmd->add_option("--robot", o->robot_path, "Robot file (YAML); default: robots/aeroengine-16dof.yaml");
  cmd->add_option("--scene", o->scene_path, "Scene file (YAML); default: scenes/combustor.yaml");
  cmd->add_option("--plan", o->plan_path,
                  "A plan to play back: NAME.json of `navigate --out DIR`, insertion.json of `mission --out DIR`, "
                  "or a closed-loop log, closed-loop-steps.json of `control insert --out DIR`");
  cmd->add_option("--listen", o->listen, "HOST:PORT to serve on (default 127.0.0.1:8024; port 0: any free one)");
  cmd->add_flag("--allow-remote", o->allow_remote,
                "Also serve on a host that is not loopback (the API solves for whoever asks: only on a trusted network)");
  on_chosen(*cmd, action, o, view);
}

}  // namespace slender::cli

// The bad-input catalogue (issue 27): over a hundred malformed or nonsensical requests across
// robot files, scene files, configuration files, measured-data and waypoint CSVs and the flags of
// every command. Each runs the built `slender` (SLENDER_CLI_PATH) under a timeout, with its files
// written to a scratch directory, and must: exit with the code listed (2 malformed, 1 the answer
// is no; never 0, never a crash or a hang), say the listed text, and print no nan or inf on stdout.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace slender {
namespace {

namespace fs = std::filesystem;
using test::read_file;

/// A file of a case: its name in the case's directory, and its text.
struct File {
  std::string name, text;
};

struct Case {
  std::string name;         ///< the test's name
  std::string args;         ///< the command line; {d} is the case's directory
  int exit_code;            ///< 2 malformed, 1 the answer is no
  std::string message;      ///< said on stdout or stderr
  std::vector<File> files;  ///< written to {d} first
};

constexpr int kTimeoutSeconds = 30;

std::string source_file(const std::string& relative) { return read_file(fs::path(SLENDER_SOURCE_DIR) / relative); }

/// `text` with its first `from` replaced by `to` (the case is wrong if `from` is missing).
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) return "# the catalogue's edit found no '" + from + "'\n";
  return text.replace(at, from.size(), to);
}

File robot(const std::string& from, const std::string& to) {
  return {"robot.yaml", edit(source_file("robots/aeroengine-16dof.yaml"), from, to)};
}
File scene(const std::string& from, const std::string& to) {
  return {"scene.yaml", edit(source_file("scenes/combustor.yaml"), from, to)};
}
File text(const std::string& name, const std::string& content) { return {name, content}; }

const std::string kFriction = "cable_angle_deg,weight_kg,load_cell_n\n";
const std::string kSection = "step,payload_g,bend_deg,disk,y_mm,z_mm\n";
const std::string kCc = "pose,frame,y_mm,z_mm,heading_deg\n";
const std::string kStiffness = "pose,payload_g,deflection_mm\n";
const std::string kPath = "x_mm,y_mm,z_mm\n";

std::vector<Case> catalogue() {
  std::vector<Case> c;
  const std::string R = "--robot {d}/robot.yaml", S = "--scene {d}/scene.yaml";
  // --- robot files
  c.push_back({"RobotMissing", "robot show --robot {d}/none.yaml", 2, "none.yaml", {}});
  c.push_back({"RobotEmpty", "robot show " + R, 2, "robot.yaml", {text("robot.yaml", "")}});
  c.push_back({"RobotNotYaml", "robot show " + R, 2, "robot.yaml", {text("robot.yaml", "{[: nonsense\n")}});
  c.push_back({"RobotAList", "robot show " + R, 2, "robot.yaml", {text("robot.yaml", "- 1\n- 2\n")}});
  c.push_back({"RobotBinary", "robot show " + R, 2, "robot.yaml", {text("robot.yaml", std::string("\x01\x02\xff\xfe", 4))}});
  c.push_back({"RobotUnknownKey", "check " + R, 2, "gravity_m_s", {robot("gravity_m_s2", "gravity_m_s")}});
  c.push_back({"RobotFormatVersion", "check " + R, 2, "format_version", {robot("format_version: 1", "format_version: 7")}});
  c.push_back({"RobotNegativeMass", "fk " + R, 2, "mass_g", {robot("mass_g: 1.764625", "mass_g: -1")}});
  c.push_back({"RobotNanMass", "fk " + R, 2, "mass_g", {robot("mass_g: 1.764625", "mass_g: .nan")}});
  c.push_back({"RobotInfLength", "fk " + R, 2, "length_mm", {robot("length_mm: 55", "length_mm: .inf")}});
  c.push_back({"RobotTextNumber", "fk " + R, 2, "length_mm", {robot("length_mm: 55", "length_mm: long")}});
  c.push_back({"RobotZeroJoints", "fk " + R, 2, "joints", {robot("joints: 8", "joints: 0")}});
  c.push_back({"RobotHugeJoints", "fk " + R, 2, "joints", {robot("joints: 8", "joints: 100000000")}});
  c.push_back({"RobotInterlockOver90", "fk " + R, 2, "interlock", {robot("positive: 11.25", "positive: 95")}});
  c.push_back({"RobotUnknownJointKind", "fk " + R, 2, "joint", {robot("joint: bevelled", "joint: hinge")}});
  c.push_back({"RobotRodCountThree", "fk " + R, 2, "rod_count", {robot("rod_count: 2", "rod_count: 3")}});
  c.push_back({"RobotCableDiameterNegative", "fk " + R, 2, "diameter_mm", {robot("diameter_mm: 0.90", "diameter_mm: -0.9")}});
  c.push_back({"RobotRatedAboveBreaking", "fk " + R, 2, "rated", {robot("rated_load_n: 185", "rated_load_n: 900")}});
  c.push_back({"RobotUnknownStage", "fk " + R, 2, "stage", {robot("- {stage: body}   # section 1", "- {stage: bdy}")}});
  c.push_back({"RobotFrictionTwoCoefficients", "fk " + R, 2, "mu_coefficients",
               {robot("mu_coefficients: [0.124102, 0.00352734, 0.000213522]", "mu_coefficients: [0.1, 0.2]")}});
  c.push_back({"RobotMaterialAList", "check " + R, 2, "material", {robot("material: NiTi}", "material: [1, 2]}")}});
  c.push_back({"RobotSwappedInterlocksCheck", "check " + R, 1, "interlocks stop it at 10.00°",
               {robot("interlock_deg: {positive: 11.25, negative: 1.25}", "interlock_deg: {positive: 1.25, negative: 11.25}")}});
  c.push_back({"RobotSwappedInterlocksShapeCc", "fk --shape cc " + R, 2, "interlocks stop it at 10.00°",
               {robot("interlock_deg: {positive: 11.25, negative: 1.25}", "interlock_deg: {positive: 1.25, negative: 11.25}")}});
  c.push_back({"RobotADirectory", "robot show --robot {d}", 2, "", {}});
  // --- scene files
  c.push_back({"SceneMissing", "reach --scene {d}/none.yaml", 2, "none.yaml", {}});
  c.push_back({"SceneEmpty", "reach " + S, 2, "scene.yaml", {text("scene.yaml", "")}});
  c.push_back({"SceneNotYaml", "navigate " + S, 2, "scene.yaml", {text("scene.yaml", "port: [\n")}});
  c.push_back({"SceneUnknownKey", "navigate " + S, 2, "toool", {scene("tool:", "toool:")}});
  c.push_back({"SceneNegativeRadius", "navigate " + S, 2, "midline_radius_mm", {scene("midline_radius_mm: 564", "midline_radius_mm: -564")}});
  c.push_back({"SceneNanDiameter", "navigate " + S, 2, "diameter_mm", {scene("diameter_mm: 16", "diameter_mm: .nan")}});
  c.push_back({"SceneZeroDirection", "navigate " + S, 2, "direction", {scene("direction: [0, 0, -1]", "direction: [0, 0, 0]")}});
  c.push_back({"ScenePortNarrowerThanRobot", "navigate " + S, 2, "port", {scene("diameter_mm: 16", "diameter_mm: 5")}});
  c.push_back({"SceneNegativeToolMass", "mission " + S, 2, "mass_g", {scene("mass_g: 125", "mass_g: -125")}});
  c.push_back({"SceneHugeOffset", "navigate " + S, 2, "offset", {scene("offset_mm: 25", "offset_mm: 500")}});
  c.push_back({"SceneFormatVersion", "navigate " + S, 2, "format_version", {scene("format_version: 1", "format_version: 0")}});
  // --- configuration files
  c.push_back({"ConfigMissing", "fk --config {d}/none.yaml", 2, "none.yaml", {}});
  c.push_back({"ConfigEmpty", "fk --config {d}/c.yaml", 2, "no configuration", {text("c.yaml", "")}});
  c.push_back({"ConfigBoth", "fk --config {d}/c.yaml", 2, "not both",
               {text("c.yaml", "sections_deg: [0,0,0,0,0,0,0,0,0,0,[0,0],[0,0],[0,0]]\njoints_deg: [0]\n")}});
  c.push_back({"ConfigShortList", "fk --config {d}/c.yaml", 2, "13 entries", {text("c.yaml", "sections_deg: [0, 0]\n")}});
  c.push_back({"ConfigNan", "fk --config {d}/c.yaml", 2, "sections_deg",
               {text("c.yaml", "sections_deg: [.nan,0,0,0,0,0,0,0,0,0,[0,0],[0,0],[0,0]]\n")}});
  c.push_back({"ConfigBeyondInterlock", "fk --config {d}/c.yaml", 2, "interlock",
               {text("c.yaml", "sections_deg: [170,0,0,0,0,0,0,0,0,0,[0,0],[0,0],[0,0]]\n")}});
  c.push_back({"ConfigUnknownKey", "fk --config {d}/c.yaml", 2, "section_deg", {text("c.yaml", "section_deg: [0]\n")}});
  c.push_back({"ConfigJointsShort", "cables --config {d}/c.yaml", 2, "angles", {text("c.yaml", "joints_deg: [0, 1]\n")}});
  // --- measured data: friction (test i)
  const std::string fr = "experiment friction --out {d}/out --data {d}/f.csv";
  c.push_back({"FrictionCsvMissing", "experiment friction --out {d}/out --data {d}/none.csv", 2, "none.csv", {}});
  c.push_back({"FrictionCsvEmpty", fr, 2, "f.csv", {text("f.csv", "")}});
  c.push_back({"FrictionCsvHeaderOnly", fr, 2, "f.csv", {text("f.csv", kFriction)}});
  c.push_back({"FrictionCsvMissingColumn", fr, 2, "load_cell_n", {text("f.csv", "cable_angle_deg,weight_kg\n5,1\n")}});
  c.push_back({"FrictionCsvNan", fr, 2, "nan", {text("f.csv", kFriction + "5,1,nan\n10,1,10\n15,1,10\n")}});
  c.push_back({"FrictionCsvInf", fr, 2, "inf", {text("f.csv", kFriction + "5,1,inf\n10,1,10\n15,1,10\n")}});
  c.push_back({"FrictionCsvText", fr, 2, "heavy", {text("f.csv", kFriction + "5,heavy,10\n10,1,10\n15,1,10\n")}});
  c.push_back({"FrictionCsvShortRow", fr, 2, "f.csv", {text("f.csv", kFriction + "5,1\n10,1,10\n15,1,10\n")}});
  c.push_back({"FrictionCsvNegativeWeight", fr, 2, "weight", {text("f.csv", kFriction + "5,-1,10\n10,1,10\n15,1,10\n")}});
  c.push_back({"FrictionCsvTwoAngles", fr, 2, "angle", {text("f.csv", kFriction + "5,1,10\n10,1,10.1\n")}});
  c.push_back({"FrictionBelowWeightsWriteRobot",
               "experiment friction --out {d}/out --data {d}/f.csv --write-robot {d}/fitted.yaml", 1, "not writing",
               {text("f.csv", kFriction + "5,1,9.5\n5,2,19\n10,1,9.4\n10,2,18.9\n15,1,9.3\n15,2,18.7\n")}});
  // --- measured data: tests ii-iv
  c.push_back({"SectionCsvMissing", "experiment section --out {d}/out --measured {d}/none.csv", 2, "none.csv", {}});
  c.push_back({"SectionCsvEmpty", "experiment section --out {d}/out --measured {d}/m.csv", 2, "m.csv", {text("m.csv", "")}});
  c.push_back({"SectionCsvNan", "experiment section --out {d}/out --measured {d}/m.csv", 2, "nan",
               {text("m.csv", kSection + "0,0,0,1,nan,0\n")}});
  c.push_back({"SectionCsvDiskBeyond", "experiment section --out {d}/out --measured {d}/m.csv", 2, "disk",
               {text("m.csv", kSection + "0,0,0,99,6.8,0\n")}});
  c.push_back({"SectionCsvWrongHeader", "experiment section --out {d}/out --measured {d}/m.csv", 2, "m.csv",
               {text("m.csv", "a,b,c\n1,2,3\n")}});
  c.push_back({"CcCsvNan", "experiment cc --out {d}/out --measured {d}/m.csv", 2, "nan", {text("m.csv", kCc + "0,1,nan,0,0\n")}});
  c.push_back({"CcCsvBadPose", "experiment cc --out {d}/out --measured {d}/m.csv", 2, "pose", {text("m.csv", kCc + "7,1,55,0,0\n")}});
  c.push_back({"CcCsvFrameBeyond", "experiment cc --out {d}/out --measured {d}/m.csv", 2, "frame",
               {text("m.csv", kCc + "0,99,55,0,0\n")}});
  c.push_back({"StiffnessCsvNegative", "experiment stiffness --out {d}/out --measured {d}/m.csv", 2, "m.csv",
               {text("m.csv", kStiffness + "0,45.4,-3\n")}});
  c.push_back({"StiffnessCsvInf", "experiment stiffness --out {d}/out --measured {d}/m.csv", 2, "inf",
               {text("m.csv", kStiffness + "0,inf,3\n")}});
  c.push_back({"FitMeasuredMissing", "fit --measured {d}/none.csv", 2, "none.csv", {}});
  c.push_back({"FitMeasuredEmpty", "fit --measured {d}/m.csv", 2, "m.csv", {text("m.csv", "")}});
  c.push_back({"FitUnknownParameter", "fit --measured " + std::string(SLENDER_SOURCE_DIR) + "/data/cc-test-iii-synthetic.csv --params mass",
               2, "mass", {}});
  // --- waypoint CSVs
  c.push_back({"PathCsvMissing", "navigate --path-csv {d}/none.csv", 2, "none.csv", {}});
  c.push_back({"PathCsvEmpty", "navigate --path-csv {d}/p.csv", 2, "p.csv", {text("p.csv", "")}});
  c.push_back({"PathCsvOnePoint", "navigate --path-csv {d}/p.csv", 2, "p.csv", {text("p.csv", kPath + "0,35,653\n")}});
  c.push_back({"PathCsvNan", "navigate --path-csv {d}/p.csv", 2, "nan", {text("p.csv", kPath + "0,35,653\n0,nan,600\n")}});
  c.push_back({"PathCsvRepeatedPoint", "navigate --path-csv {d}/p.csv", 2, "p.csv",
               {text("p.csv", kPath + "0,35,653\n0,35,653\n")}});
  // --- flags: commands and subcommands
  c.push_back({"NoCommand", "", 2, "needs a subcommand", {}});
  c.push_back({"UnknownCommand", "bogus", 2, "'bogus' is not a subcommand of 'slender'", {}});
  c.push_back({"UnknownSubcommandStatics", "statics invers", 2, "'invers' is not a subcommand", {}});
  c.push_back({"UnknownSubcommandExperiment", "experiment frction", 2, "'frction' is not a subcommand", {}});
  c.push_back({"UnknownSubcommandControl", "control hld", 2, "'hld' is not a subcommand", {}});
  c.push_back({"UnknownSubcommandExport", "export urd", 2, "'urd' is not a subcommand", {}});
  c.push_back({"UnknownSubcommandRobot", "robot sho", 2, "'sho' is not a subcommand", {}});
  c.push_back({"MissingSubcommandControl", "control", 2, "needs a subcommand", {}});
  c.push_back({"UnknownFlag", "fk --bogus", 2, "--bogus", {}});
  c.push_back({"FlagWithoutValue", "fk --sections-deg", 2, "--sections-deg", {}});
  // --- flags: configurations
  c.push_back({"SectionsEmptyLastItem", "fk --sections-deg 0,0,0,0,0,0,0,0,0,0,0:0,0:0,", 2, "item 13", {}});
  c.push_back({"SectionsEmptyText", "fk --sections-deg ''", 2, "--sections-deg", {}});
  c.push_back({"SectionsTooFew", "cables --sections-deg 0,0", 2, "expected 13 values", {}});
  c.push_back({"SectionsNan", "fk --sections-deg nan,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0", 2, "not a number", {}});
  c.push_back({"SectionsInf", "fk --sections-deg inf,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0", 2, "not a number", {}});
  c.push_back({"SectionsTwoColons", "fk --sections-deg 0,0,0,0,0,0,0,0,0,0,0:0:0,0:0,0:0", 2, "more than one ':'", {}});
  c.push_back({"SectionsPhiOnOneDof", "fk --sections-deg 0:5,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0", 2, "1 DoF", {}});
  c.push_back({"SectionsNoPhiOnTwoDof", "fk --sections-deg 0,0,0,0,0,0,0,0,0,0,0,0:0,0:0", 2, "2 DoF", {}});
  c.push_back({"SectionsBeyondInterlock", "statics inverse --sections-deg 170,0,0,0,0,0,0,0,0,0,0:0,0:0,0:0", 2,
               "interlock", {}});
  c.push_back({"JointsTooFew", "fk --joints-deg 1,2,3", 2, "joint angles", {}});
  c.push_back({"JointsEmptyItem", "fk --joints-deg 1,,3", 2, "item 2", {}});
  c.push_back({"SectionsAndJoints", "fk --sections-deg 0 --joints-deg 0", 2, "excludes", {}});
  c.push_back({"ShapeUnknown", "fk --shape s", 2, "--shape", {}});
  c.push_back({"CcRadiusZero", "fk --shape cc --cc-radius-mm 0", 2, "--cc-radius-mm: 0 is out of range (must be > 0)", {}});
  c.push_back({"CcRadiusNan", "cables --shape cc --cc-radius-mm nan", 2, "--cc-radius-mm: nan is not a finite number", {}});
  // --- friction that can stick: the law and its state file
  c.push_back({"StickOnInverse", "statics inverse --friction stick", 2, "stick is a hold's law", {}});
  c.push_back({"StateWithFrictionNone", "statics forward --friction none --state {d}/s.json", 2,
               "s.json: a friction state starts a hold with stick cables", {text("s.json", "{}")}});
  c.push_back({"StateMissing", "statics forward --friction stick --state {d}/none.json", 2, "none.json", {}});
  c.push_back({"StateNotJson", "statics forward --friction stick --state {d}/s.json", 2, "s.json",
               {text("s.json", "{ not json")}});
  c.push_back({"StateOtherRobot", "statics forward --friction stick --state {d}/s.json", 2, "robot",
               {text("s.json", R"({"robot": "tdcr-two-segment", "converged": true, "cables": []})")}});
  c.push_back({"StateWrongCableCount", "statics forward --friction stick --state {d}/s.json", 2,
               "key 'cables': 1 cables, the robot 'aeroengine-16dof' has 29",
               {text("s.json", R"({"robot": "aeroengine-16dof", "converged": true, "cables": [{"name": "s1+"}]})")}});
  c.push_back({"StateNotConverged", "statics forward --friction stick --state {d}/s.json", 2, "converged",
               {text("s.json", R"({"robot": "aeroengine-16dof", "converged": false})")}});
  c.push_back({"StickWithTensions", "statics forward --friction stick --tensions-n 5", 2, "not --hold or --tensions-n", {}});
  // --- flags: loads
  c.push_back({"PayloadNan", "statics inverse --payload-g nan", 2, "--payload-g: nan is not a finite number", {}});
  c.push_back({"PayloadInf", "statics inverse --payload-g inf", 2, "--payload-g: inf is not a finite number", {}});
  c.push_back({"PayloadMinusInf", "statics forward --payload-g -inf --tensions-n 5", 2, "--payload-g: -inf", {}});
  c.push_back({"PayloadHuge", "statics inverse --payload-g 1e999", 2, "--payload-g: 1e999 is not a finite number", {}});
  c.push_back({"PayloadNegative", "statics inverse --payload-g -5", 2, "(must be ≥ 0) [g]", {}});
  c.push_back({"PayloadText", "statics inverse --payload-g heavy", 2, "--payload-g", {}});
  c.push_back({"ToolForceTwoNumbers", "statics inverse --tool-force-n 1,2", 2, "--tool-force-n", {}});
  c.push_back({"ToolForceNan", "statics inverse --tool-force-n 1,nan,2", 2, "--tool-force-n", {}});
  c.push_back({"ToolMomentInf", "statics inverse --tool-moment-nm inf,0,0", 2, "--tool-moment-nm", {}});
  c.push_back({"FrictionUnknownWord", "statics inverse --friction grip", 2, "grip", {}});
  c.push_back({"FrictionUnknownCable", "statics inverse --friction s99+=pull", 2, "s99+", {}});
  c.push_back({"MaxIterationsZero", "statics inverse --max-iterations 0", 2, "--max-iterations", {}});
  c.push_back({"MaxIterationsNan", "statics inverse --max-iterations nan", 2, "--max-iterations", {}});
  c.push_back({"ForwardNeitherInput", "statics forward", 2, "exactly one of --tensions-n or --displacements-mm", {}});
  c.push_back({"ForwardTensionsShort", "statics forward --tensions-n 5,5", 2, "--tensions-n", {}});
  c.push_back({"ForwardTensionsNan", "statics forward --tensions-n nan", 2, "--tensions-n", {}});
  c.push_back({"ForwardDisplacementsEmpty", "statics forward --displacements-mm ''", 2, "--displacements-mm", {}});
  c.push_back({"StiffnessPayloadsNan", "stiffness --payloads-g 10,nan", 2, "--payloads-g", {}});
  c.push_back({"StiffnessPayloadsNegative", "stiffness --payloads-g -10", 2, "--payloads-g", {}});
  c.push_back({"StiffnessHoldUnknown", "stiffness --hold grip", 2, "--hold", {}});
  // --- flags: planning
  c.push_back({"StepTooFine", "navigate --step-mm 0.001", 2, "--step-mm: 0.001 is out of range (must be ≥ 0.05) [mm]", {}});
  c.push_back({"StepNan", "mission --step-mm nan", 2, "--step-mm: nan is not a finite number", {}});
  c.push_back({"StepNegative", "navigate --step-mm -1", 2, "--step-mm", {}});
  c.push_back({"StaticsEveryZero", "navigate --statics-every-mm 0", 2, "--statics-every-mm: 0 is out of range", {}});
  c.push_back({"FeedSpeedInf", "navigate --feed-speed-mm-s inf", 2, "--feed-speed-mm-s: inf is not a finite number", {}});
  c.push_back({"CableSpeedZero", "mission --max-cable-speed-mm-s 0", 2, "--max-cable-speed-mm-s", {}});
  c.push_back({"RateNan", "navigate --rate-hz nan", 2, "--rate-hz: nan", {}});
  c.push_back({"ToFeedBeyond", "navigate --to-feed-mm 5000", 2, "beyond the full insertion", {}});
  c.push_back({"ToFeedNegative", "navigate --to-feed-mm -5", 2, "--to-feed-mm", {}});
  c.push_back({"FollowUnknown", "navigate --follow sideways", 2, "--follow", {}});
  c.push_back({"FollowLoadedNoStatics", "navigate --follow loaded --no-statics", 2, "needs the statics", {}});
  c.push_back({"PortContactNoStatics", "navigate --port-contact --no-statics", 2, "needs the statics", {}});
  c.push_back({"TableEveryZero", "navigate --table-every-mm 0", 2, "--table-every-mm", {}});
  c.push_back({"ProgressAndQuiet", "navigate --progress --quiet", 2, "excludes", {}});
  c.push_back({"ReachTargetOnAxis", "reach --target-mm 0,0,0", 2, "not a point on a liner", {}});
  c.push_back({"ReachTargetInThePort", "reach --target-mm 0,35,640", 2, "not a point on a liner", {}});
  c.push_back({"ReachTargetBeyondAxialWall", "reach --target-mm 200,0,614", 2, "not a point on a liner", {}});
  c.push_back({"ReachTargetTwoNumbers", "reach --target-mm 0,614", 2, "--target-mm", {}});
  c.push_back({"ReachTargetWithPatch", "reach --patch --target-mm 0,0,614", 2, "excludes", {}});
  c.push_back({"ReachRateHzNotOffered", "reach --rate-hz 100", 2, "--rate-hz", {}});
  c.push_back({"ReachNoStaticsNotOffered", "reach --no-statics", 2, "--no-statics", {}});
  c.push_back({"ReachStepNotOffered", "reach --step-mm 2", 2, "--step-mm", {}});
  c.push_back({"ReachPatchPointsZero", "reach --patch --patch-points 0", 2, "--patch-points: 0 is out of range (must be 1 to 41)", {}});
  c.push_back({"ReachPatchOffsetHalfRound", "reach --patch-offset-mm 5000", 2, "half the outer liner's circumference", {}});
  c.push_back({"ReachPatchOffsetNan", "reach --patch-offset-mm nan", 2, "--patch-offset-mm: nan is not a finite number", {}});
  c.push_back({"ReachOutWithoutPatch", "reach --out {d}/o", 2, "--out requires --patch", {}});
  c.push_back({"MissionPatchSizeZero", "mission --patch-size-mm 0 --out {d}/m", 2, "--patch-size-mm", {}});
  c.push_back({"MissionPatchPoints99", "mission --patch-points 99 --out {d}/m", 2, "--patch-points: 99 is out of range", {}});
  c.push_back({"MissionNothingReachable",
               "mission --to-feed-mm 50 --no-statics --no-port-contact --patch-points 1 --out {d}/m", 1,
               "no point of the repair patch is reachable", {}});
  c.push_back({"MissionOutIsAFile", "mission --out {d}/f.txt", 2, "exists and is not a directory", {text("f.txt", "x\n")}});
  c.push_back({"MissionOutHoldsOtherFiles", "mission --out {d}", 2, "holds files of something else", {text("notes.txt", "x\n")}});
  c.push_back({"MissionOutRoot", "mission --out /", 2, "give a directory below the root", {}});
  // --- flags: control
  c.push_back({"ControlHoldCyclesZero", "control hold --cycles 0", 2, "--cycles: 0 is out of range (must be 1 to 1000)", {}});
  c.push_back({"ControlHoldGainTwo", "control hold --gain 2", 2, "--gain: 2 is out of range (must be 1e-06 to 1)", {}});
  c.push_back({"ControlHoldGainNan", "control hold --gain nan", 2, "--gain: nan is not a finite number", {}});
  c.push_back({"ControlHoldToleranceInf", "control hold --tolerance-mm inf", 2, "--tolerance-mm: inf", {}});
  c.push_back({"ControlHoldMeasureUnknown", "control hold --measure elbow", 2, "--measure", {}});
  c.push_back({"ControlInsertNoStatics", "control insert --no-statics", 2, "--no-statics", {}});
  c.push_back({"ControlInsertFromFeedNan", "control insert --from-feed-mm nan", 2, "--from-feed-mm: nan", {}});
  // --- flags: experiments, fit, export
  c.push_back({"ExperimentSectionStepsZero", "experiment section --steps 0 --out {d}/o", 2, "--steps", {}});
  c.push_back({"ExperimentSectionPayloadNan", "experiment section --payload-g nan --out {d}/o", 2, "--payload-g: nan", {}});
  c.push_back({"ExperimentCcRadiusNegative", "experiment cc --radius-mm -1 --out {d}/o", 2, "--radius-mm", {}});
  c.push_back({"ExperimentCcNoiseWithoutFile", "experiment cc --noise-mm 1 --out {d}/o", 2, "--write-synthetic", {}});
  c.push_back({"ExperimentStiffnessPayloadsText", "experiment stiffness --payloads-g a,b --out {d}/o", 2, "--payloads-g", {}});
  c.push_back({"ExperimentSyntheticUnnamed", "experiment stiffness --write-synthetic {d}/s.csv", 2,
               "the file's name must say that it is synthetic", {}});
  c.push_back({"ExperimentPerturbUnknown",
               "experiment section --write-synthetic {d}/s-synthetic.csv --perturb bogus=2 --out {d}/o", 2, "bogus", {}});
  c.push_back({"ExperimentSeedNan", "experiment cc --write-synthetic {d}/s-synthetic.csv --seed nan --out {d}/o", 2, "--seed", {}});
  c.push_back({"FitRadiusInf", "fit --measured " + std::string(SLENDER_SOURCE_DIR) + "/data/cc-test-iii-synthetic.csv --radius-mm inf",
               2, "--radius-mm: inf", {}});
  c.push_back({"FitIterationsHuge", "fit --measured " + std::string(SLENDER_SOURCE_DIR) + "/data/cc-test-iii-synthetic.csv --max-iterations 5000",
               2, "--max-iterations", {}});
  // --rig (issue 16): an unknown pose, and the --file-base it replaced.
  c.push_back({"ExperimentRigUnknown", "experiment stiffness --rig sideways --out {d}/o", 2, "--rig: sideways", {}});
  c.push_back({"StiffnessRigUnknown", "stiffness --rig upright", 2, "--rig: upright", {}});
  c.push_back({"FitRigUnknown", "fit --measured " + std::string(SLENDER_SOURCE_DIR) + "/data/cc-test-iii-synthetic.csv --rig tilted",
               2, "--rig: tilted", {}});
  c.push_back({"ExperimentFileBaseReplaced", "experiment cc --file-base --out {d}/o", 2, "replaced by --rig file", {}});
  c.push_back({"StiffnessFileBaseReplaced", "stiffness --file-base", 2, "replaced by --rig file", {}});
  c.push_back({"ExportUrdfSamplesZero", "export urdf --samples 0", 2, "--samples", {}});
  // --- slender view: refused before it serves
  c.push_back({"ViewRemoteHost", "view --listen 0.0.0.0:8024", 2, "--allow-remote", {}});
  c.push_back({"ViewListenNoPort", "view --listen 127.0.0.1", 2, "HOST:PORT", {}});
  c.push_back({"ViewPortTooLarge", "view --listen 127.0.0.1:70000", 2, "0 to 65535", {}});
  c.push_back({"ViewPlanNotJson", "view --listen 127.0.0.1:0 --plan {d}/plan.json", 2, "plan.json",
               {text("plan.json", "{ not json")}});
  c.push_back({"ViewPlanNotAPlan", "view --listen 127.0.0.1:0 --plan {d}/plan.json", 2, "step_details",
               {text("plan.json", "{\"schema\": \"slender.plan/1\"}")}});
  return c;
}

// The case's name, not its bytes, in gtest's and ctest's output.
void PrintTo(const Case& k, std::ostream* os) { *os << k.name; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, IsRefusedWithItsMessage) {
  ASSERT_STRNE(SLENDER_CLI_PATH, "") << "the slender CLI was not built";
  const Case& k = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("slender-bad-input-" + k.name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const File& f : k.files) std::ofstream(dir / f.name, std::ios::binary) << f.text;
  std::string args = k.args;
  for (auto at = args.find("{d}"); at != std::string::npos; at = args.find("{d}")) args.replace(at, 3, dir.string());
  const std::string command = "cd '" + dir.string() + "' && timeout " + std::to_string(kTimeoutSeconds) + " '" +
                              SLENDER_CLI_PATH + "' " + args + " >'" + (dir / "stdout").string() + "' 2>'" +
                              (dir / "stderr").string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << k.args;
  const int code = WEXITSTATUS(status);
  const std::string out = read_file(dir / "stdout"), err = read_file(dir / "stderr");
  EXPECT_NE(code, 124) << k.args << ": no answer within " << kTimeoutSeconds << " s";
  EXPECT_LT(code, 128) << k.args << ": killed by signal " << code - 128 << "\n" << err;
  EXPECT_EQ(code, k.exit_code) << k.args << "\nstdout:\n" << out << "\nstderr:\n" << err;
  EXPECT_THAT(out + err, ::testing::HasSubstr(k.message)) << k.args;
  static const std::regex kNonFinite(R"((^|[^A-Za-z])[-+]?(nan|inf|infinity)([^A-Za-z]|$))", std::regex::icase);
  EXPECT_FALSE(std::regex_search(out, kNonFinite)) << k.args << ": stdout holds nan or inf:\n" << out;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Case>& case_info) { return case_info.param.name; });

TEST(BadInputCatalogue, HoldsAtLeastAHundredCases) { EXPECT_GE(catalogue().size(), 100u); }

}  // namespace
}  // namespace slender

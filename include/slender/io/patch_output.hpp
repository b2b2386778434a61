#pragma once
/// Tool placement as text: one target's placement, and the repair patch's reach map
/// (planning/work_site.hpp) as a table, CSV, JSON and SVG; grid places and lengths in mm, angles
/// in degrees.
#include <string>

#include <nlohmann/json.hpp>

#include "slender/io/csv_metadata.hpp"
#include "slender/planning/placement.hpp"
#include "slender/planning/work_site.hpp"

namespace slender::io {

/// One placement: the target, reached or not and how far off, held and clear, the tip sections'
/// configuration. `stand_off`: the tool's [m].
std::string reach_text(const planning::ReachTarget& target, const planning::ReachResult& result, double stand_off);

/// One row per point, then the coverage and what the columns mean.
std::string patch_table(const planning::PatchMap& map);
/// One row per point: axial_mm, circumferential_mm, status, reached, held, clear, errors, clearance, peak tension.
std::string patch_csv(const planning::PatchMap& map);
/// Its sidecar metadata (csv_metadata.hpp): what the rows are, the coverage.
CsvMetadata patch_csv_metadata(const planning::PatchMap& map);
/// "slender.reach-patch/1": the coverage and every target's reach_to_json with its grid place.
nlohmann::json patch_to_json(const planning::PatchMap& map);
/// The grid over the liner, reached-and-held points apart from the rest.
std::string patch_svg(const planning::PatchMap& map);

/// The tool's placement over the patch for a controller (planning::place_tool): the target, the
/// reach's answer, the moves to it; complete or why not.
nlohmann::json placement_to_json(const planning::Placement& placement);
/// The same as a line or two of text.
std::string placement_to_text(const planning::Placement& placement);

}  // namespace slender::io

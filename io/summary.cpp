// summary.json through nlohmann::json.
#include "summary.hpp"

#include "atomic_file.hpp"
#include "version.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

namespace dsph::io {

void write_summary(const std::filesystem::path& path, const RunSummary& s) {
  nlohmann::ordered_json j;
  j["case"] = s.case_name;
  j["status"] = s.status;
  j["particles"] = {{"fluid", s.fluid_particles}, {"ghost", s.ghost_particles}};
  j["steps"] = s.steps;
  j["dt_s"] = s.dt;
  j["end_time_s"] = s.end_time;
  j["wall_time_s"] = s.wall_time_s;
  const OutputTimes& o = s.output_times;
  j["output_wall_time_s"] = {
      {"frames", o.frames_s},
      {"pictures", o.pictures_s},
      {"checkpoints", o.checkpoints_s},
      {"ledger_rows", o.ledger_s},
      {"ledger_plots", o.plots_s},
      {"share_of_wall_time", s.wall_time_s > 0.0 ? o.total() / s.wall_time_s : 0.0}};
  j["particle_stage_updates_per_s"] = s.particle_stage_updates_per_s;
  j["final_relative_balance_residual"] = s.final_relative_balance_residual;
  j["max_relative_identity_residual"] = s.max_relative_identity_residual;
  j["max_relative_eq17_residual"] = s.max_relative_eq17_residual;
  j["ghost_extension"] = {{"shepard_fallbacks", s.shepard_fallbacks},
                          {"mirror_nodes_without_fluid", s.mirror_nodes_without_fluid}};
  j["particles_inside_bodies"] = {{"largest_count", s.particles_inside_bodies},
                                  {"deepest_below_surface_dx", s.max_penetration_dx},
                                  // Within 0.5 dx of the surface, and deeper.
                                  {"grazing_largest_count", s.largest_grazing},
                                  {"grazing_samples", s.grazing_samples},
                                  {"entry_largest_count", s.largest_entry},
                                  {"entry_samples", s.entry_samples},
                                  {"entry_episodes", s.entry_episodes}};
  j["trackers"] = {{"count", s.trackers}, {"projections", s.tracker_projections}};
  if (s.restarted_from_step >= 0)
    j["restarted_from_step"] = s.restarted_from_step;
  if (!s.last_checkpoint.empty())
    j["last_checkpoint"] = s.last_checkpoint;
  j["threads"] = s.threads;
  if (!s.message.empty())
    j["message"] = s.message;
  j["version"] = version;
  write_file_atomically(path.string(), j.dump(2) + "\n");
}

std::string read_summary_status(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    return "";
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("status") || !j["status"].is_string())
    return "";
  return j["status"].get<std::string>();
}

} // namespace dsph::io

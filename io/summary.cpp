// summary.json through nlohmann::json.
#include "summary.hpp"

#include "base/atomic_file.hpp"
#include "base/version.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace dsph::io {

namespace {

nlohmann::ordered_json statistics_json(const SeriesStatistics& s) {
  return {{"mean", s.mean}, {"rms", s.rms}, {"min", s.min}, {"max", s.max}};
}

// NaN (no frequency) as null.
nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json force_statistics_json(const ForceStatistics& f) {
  nlohmann::ordered_json j;
  j["window_s"] = {f.t0, f.t1};
  j["samples"] = f.samples;
  j["frequency_resolution_Hz"] = f.frequency_resolution;
  j["strouhal_resolution"] = f.strouhal_resolution;
  nlohmann::ordered_json bodies = nlohmann::ordered_json::object();
  for (const BodyForceStatistics& b : f.bodies) {
    bodies[b.body] = {
        {"Cd", statistics_json(b.Cd)},
        {"Cd_p", statistics_json(b.Cd_p)},
        {"Cd_v", statistics_json(b.Cd_v)},
        {"Cl", statistics_json(b.Cl)},
        // The shedding's, null when the lift does not shed.
        {"Cl_frequency_Hz", number_or_null(b.frequency)},
        {"strouhal", number_or_null(b.strouhal)},
        {"shedding_amplitude", b.shedding_amplitude},
        {"Cl_strongest_tone",
         {{"frequency_Hz", number_or_null(b.peak.frequency)},
          {"amplitude", b.peak.amplitude},
          {"acoustic_mode", b.peak_mode.empty() ? nlohmann::ordered_json(nullptr)
                                                : nlohmann::ordered_json(b.peak_mode)}}}};
    if (b.Cd_cycle && b.Cl_cycle) {
      auto cycle = [](const SheddingCycle& c) {
        return nlohmann::ordered_json{
            {"mean", c.mean}, {"min", c.min}, {"max", c.max}, {"residual_rms", c.residual_rms}};
      };
      // The shedding's periodic part (its first harmonics): the benchmarks' extremes.
      bodies[b.body]["shedding_cycle"] = {{"harmonics", b.Cl_cycle->harmonics},
                                          {"Cd", cycle(*b.Cd_cycle)},
                                          {"Cl", cycle(*b.Cl_cycle)}};
    }
    if (b.morison)
      bodies[b.body]["morison"] = {{"Cd", b.morison->Cd},
                                   {"Ci", b.morison->Ci},
                                   {"misfit", b.morison->misfit},
                                   {"samples", b.morison->samples}};
  }
  j["bodies"] = bodies;
  return j;
}

nlohmann::ordered_json probe_readings_json(const ProbeReport& p) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  if (p.pressure_difference) {
    const PressureDifference& d = *p.pressure_difference;
    j["pressure_difference"] = {{"probes", p.pressure_probes},
                                {"Pa", statistics_json(d.dp)},
                                {"last_Pa", d.last},
                                {"samples", d.samples}};
    if (!p.lift_body.empty())
      // Schäfer & Turek's 2D-2 reading: Δp's cycle half a period after the lift's maximum.
      j["pressure_difference"]["half_period_after_lift_max"] = {
          {"body", p.lift_body}, {"Pa", d.half_period_after_lift_max}};
  }
  if (p.recirculation)
    j["recirculation"] = {{"probe", p.recirculation_probe},
                          {"length_m", number_or_null(p.recirculation->length)},
                          {"t_s", p.recirculation->t}};
  return j;
}

} // namespace

void write_analysis(const std::filesystem::path& path, const ForceStatistics* f,
                    const ProbeReport& probes) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  if (f)
    j["force_statistics"] = force_statistics_json(*f);
  if (!probes.empty())
    j["probe_readings"] = probe_readings_json(probes);
  write_file_atomically(path.string(), j.dump(2) + "\n");
}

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
  if (s.status == "finished")
    j["velocity_noise"] = {{"rms_over_U", s.velocity_noise_over_U},
                           {"particles", s.velocity_noise_particles},
                           {"where", "fluid with |omega| >= U / L, at the end"}};
  j["trackers"] = {{"count", s.trackers}, {"projections", s.tracker_projections}};
  if (!s.open_sides.empty()) {
    j["trackers"]["dropped_at_open_sides"] = s.trackers_dropped;
    nlohmann::ordered_json open;
    for (const RunSummary::OpenSide& side : s.open_sides)
      open[side.name] = {{"side", side.side},
                         {"particles_entered", side.entered},
                         {"particles_left", side.left},
                         {"energy_carried_in_J_per_m", side.energy_carried}};
    open["fluid_particles_at_end"] = s.fluid_particles_at_end;
    open["outflow_buffer_particles_at_end"] = s.outflow_buffer_particles;
    j["open_sides"] = open;
  }
  if (!s.wall_transport.empty())
    j["wall_transport"] = {{"law", s.wall_transport},
                           {"held_particle_stages", s.transport_held_particle_stages},
                           {"held_most_at_a_stage", s.transport_held_most_at_a_stage}};
  if (s.restarted_from_step >= 0)
    j["restarted_from_step"] = s.restarted_from_step;
  if (!s.last_checkpoint.empty())
    j["last_checkpoint"] = s.last_checkpoint;
  if (s.force_statistics)
    j["force_statistics"] = force_statistics_json(*s.force_statistics);
  if (!s.free_bodies.empty()) {
    nlohmann::ordered_json bodies = nlohmann::ordered_json::object();
    for (const BodySwing& b : s.free_bodies)
      for (const DofSwing& d : b.dofs)
        bodies[b.body][d.dof] = {{"mean", d.value.mean},
                                 {"rms", d.value.rms},
                                 {"min", d.value.min},
                                 {"max", d.value.max},
                                 {"amplitude", d.amplitude},
                                 {"frequency_Hz", number_or_null(d.tone.frequency)},
                                 {"mean_velocity", d.mean_velocity},
                                 {"units", d.dof == "rotation" ? "rad, rad/s" : "m, m/s"}};
    j["free_bodies"] = bodies;
  }
  if (!s.probe_readings.empty())
    j["probe_readings"] = probe_readings_json(s.probe_readings);
  j["threads"] = s.threads;
  if (!s.instruction_set.empty())
    j["instruction_set"] = s.instruction_set;
  j["ranks"] = s.ranks;
  j["rank_imbalance"] = s.rank_imbalance;
  j["repartitions"] = s.repartitions;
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

// The field visitors of every scenario section: the one place that names a section's keys,
// in file order. scenario_json.cc runs them with a writer (struct -> JSON) and a reader (JSON
// -> struct), so the two directions cannot drift apart. A visitor calls v(key, field) for each
// field and v.Paths(key, paths) for a sweep path list (written as a string or an array);
// V::kReads tells a reader from a writer where a section must act on what it has read.
#pragma once

#include "harness/scenario/scenario_spec.h"

namespace solobench::scenario {

template <class V>
void Visit(RobotEntry& s, V& v) {
  v("robot", s.robot);
  v("variants", s.variants);
}

template <class V>
void Visit(episode::PolicySpec& s, V& v) {
  v("backend", s.backend);
  v("file", s.file);
  v("kp_Nm_per_rad", s.kp_Nm_per_rad);
  v("kd_Nm_s_per_rad", s.kd_Nm_s_per_rad);
  v("params", s.params);
  v("ignore_trained_rates", s.ignore_trained_rates);
}

// Flat in the file: {"robot": ..., "gait": ..., "backend": ..., ...}.
template <class V>
void Visit(PolicyOverride& s, V& v) {
  v("robot", s.robot);
  v("gait", s.gait);
  Visit(s.policy, v);
}

template <class V>
void Visit(sim::UnevenSpec& s, V& v) {
  v("min_height_m", s.min_height_m);
  v("max_height_m", s.max_height_m);
  v("step_m", s.step_m);
  v("downsampled_scale_m", s.downsampled_scale_m);
}

template <class V>
void Visit(sim::StepsSpec& s, V& v) {
  v("max_height_m", s.max_height_m);
  v("min_size_m", s.min_size_m);
  v("max_size_m", s.max_size_m);
  v("num_rects", s.num_rects);
  v("platform_size_m", s.platform_size_m);
  v("quantize", s.quantize);
}

template <class V>
void Visit(sim::RampSpec& s, V& v) {
  v("slope_deg", s.slope_deg);
  v("run_up_m", s.run_up_m);
  v("incline_length_m", s.incline_length_m);
  v("top_length_m", s.top_length_m);
  v("down", s.down);
}

template <class V>
void Visit(sim::StairsSpec& s, V& v) {
  v("run_up_m", s.run_up_m);
  v("step_width_m", s.step_width_m);
  v("step_height_m", s.step_height_m);
  v("num_steps", s.num_steps);
  v("landing_m", s.landing_m);
  v("down", s.down);
  v("symmetric", s.symmetric);
}

template <class V>
void Visit(sim::TerrainSpec& s, V& v) {
  v("kind", s.kind);
  v("size_m", s.size_m);
  v("horizontal_scale_m", s.horizontal_scale_m);
  v("vertical_scale_m", s.vertical_scale_m);
  v("border_m", s.border_m);
  v("wall_slope_threshold", s.wall_slope_threshold);
  v("uneven", s.uneven);
  v("steps", s.steps);
  v("ramp", s.ramp);
  v("stairs", s.stairs);
}

template <class V>
void Visit(episode::CommandSegment& s, V& v) {
  v("start_s", s.start_s);
  v("vx_m_s", s.vx_m_s);
  v("yaw_rate_rad_s", s.yaw_rate_rad_s);
}

template <class V>
void Visit(episode::WaypointSpec& s, V& v) {
  v("points_m", s.points_m);
  v("speed_m_s", s.speed_m_s);
  v("max_yaw_rate_rad_s", s.max_yaw_rate_rad_s);
  v("yaw_gain_per_s", s.yaw_gain_per_s);
  v("reach_radius_m", s.reach_radius_m);
  v("loop", s.loop);
}

template <class V>
void Visit(episode::HeadingSpec& s, V& v) {
  v("heading_rad", s.heading_rad);
  v("gain_per_s", s.gain_per_s);
  v("max_yaw_rate_rad_s", s.max_yaw_rate_rad_s);
}

template <class V>
void Visit(episode::CommandSpec& s, V& v) {
  v("kind", s.kind);
  v("vx_m_s", s.vx_m_s);
  v("yaw_rate_rad_s", s.yaw_rate_rad_s);
  v("schedule", s.schedule);
  v("waypoints", s.waypoints);
  v("heading", s.heading);
}

template <class V>
void Visit(sim::PushSpec& s, V& v) {
  v("kind", s.kind);
  v("start_s", s.start_s);
  v("interval_s", s.interval_s);
  v("x", s.x);
  v("y", s.y);
  v("duration_s", s.duration_s);
}

template <class V>
void Visit(RandomizationSection& s, V& v) {
  v("preset", s.preset);
  // the preset fills every field first, whatever the key order, so the fields given override it
  if constexpr (V::kReads) s.values = PresetValues(s.preset);
  v("friction", s.values.friction);
  v("restitution", s.values.restitution);
  v("added_base_mass_kg", s.values.added_base_mass_kg);
  v("com_shift_m", s.values.com_shift_m);
  v("joint_angle_scale", s.values.joint_angle_scale);
  v("spawn_offset_m", s.values.spawn_offset_m);
  v("spawn_yaw_rad", s.values.spawn_yaw_rad);
  v("base_lin_vel_m_s", s.values.base_lin_vel_m_s);
  v("base_ang_vel_rad_s", s.values.base_ang_vel_rad_s);
}

template <class V>
void Visit(sim::TerminationSpec& s, V& v) {
  v("on_contact", s.on_contact);
  v("contacts", s.contacts);
  v("contact_force_N", s.contact_force_N);
  v("min_base_height_m", s.min_base_height_m);
  v("max_roll_rad", s.max_roll_rad);
  v("max_pitch_rad", s.max_pitch_rad);
  v("max_base_speed_m_s", s.max_base_speed_m_s);
  v("max_joint_speed_rad_s", s.max_joint_speed_rad_s);
}

template <class V>
void Visit(metrics::MetricOptions& s, V& v) {
  v("steady_start_s", s.steady_start_s);
  v("contact_speed_m_s", s.contact_speed_m_s);
}

template <class V>
void Visit(PaperTable& s, V& v) {
  v("table", s.table);
  v("terrain", s.terrain);
}

template <class V>
void Visit(OutputSpec& s, V& v) {
  v("formats", s.formats);
  v("group_by", s.group_by);
  v("summary_metrics", s.summary_metrics);
  v("paper_table", s.paper_table);
  v("table_note", s.table_note);
}

template <class V>
void Visit(RenderSection& s, V& v) {
  v("camera", s.camera);
  v("width", s.width);
  v("height", s.height);
  v("fps", s.fps);
  v("terrain_shading", s.terrain_shading);
}

template <class V>
void Visit(GridAxis& s, V& v) {
  v.Paths("path", s.paths);
  v("values", s.values);
  v("label", s.label);
}

template <class V>
void Visit(RandomParam& s, V& v) {
  v.Paths("path", s.paths);
  v("uniform", s.uniform);
  v("choice", s.choice);
  v("label", s.label);
}

template <class V>
void Visit(RandomSweep& s, V& v) {
  v("count", s.count);
  v("seed", s.seed);
  v("params", s.params);
}

template <class V>
void Visit(SweepSpec& s, V& v) {
  v("grid", s.grid);
  v("random", s.random);
}

template <class V>
void Visit(ScenarioSpec& s, V& v) {
  v("name", s.name);
  v("description", s.description);
  v("robots", s.robots);
  v("gaits", s.gaits);
  v("policy", s.policy);
  v("policies", s.policies);
  v("terrain", s.terrain);
  v("commands", s.commands);
  v("disturbances", s.disturbances);
  v("randomization", s.randomization);
  v("termination", s.termination);
  v("duration_s", s.duration_s);
  v("physics_hz", s.physics_hz);
  v("control_hz", s.control_hz);
  v("spawn_clearance_m", s.spawn_clearance_m);
  v("solver_iterations", s.solver_iterations);
  v("episodes", s.episodes);
  v("repeats", s.repeats);
  v("seed", s.seed);
  v("metrics", s.metrics);
  v("outputs", s.outputs);
  v("render", s.render);
  v("sweep", s.sweep);
}

}  // namespace solobench::scenario

#include "fp/report/slam_report.h"

#include <cstdio>
#include <type_traits>

#include "fp/common/json_writer.h"
#include "fp/common/text_format.h"

namespace fp {

std::string FormatTraceCsv(const std::vector<EventOutcome>& trace) {
  std::string out =
      "event,time,odom_x,odom_y,odom_phi,best_node,belief,entropy,cost,map_written,new_node,"
      "loop_closure,truth_x,truth_y,truth_phi,truth_room,new_place_belief\n";
  for (const EventOutcome& o : trace) {
    // Printf, not a fixed buffer: %f of a huge pose has hundreds of digits.
    out += Printf("%d,%.6f,%.4f,%.4f,%.5f,%d,%.6g,%.6g,%.6g,%d,%d,%d", o.event, o.timestamp,
                  o.odometry.x, o.odometry.y, o.odometry.phi, o.best_node, o.best_belief, o.entropy,
                  o.best_cost, o.map_written ? 1 : 0, o.new_node ? 1 : 0, o.loop_closure ? 1 : 0);
    if (o.truth) {
      out += Printf(",%.4f,%.4f,%.5f,%d", o.truth->pose.x, o.truth->pose.y, o.truth->pose.phi,
                    o.truth->room);
    } else {
      out += ",,,,";
    }
    // Last, after the truth columns, so that every other column keeps its place.
    out += Printf(",%.6g\n", o.new_place_belief);
  }
  return out;
}

namespace {

template <typename T>
void NumberOrNull(JsonWriter& w, const std::optional<T>& value) {
  if (!value) {
    w.Null();
  } else if constexpr (std::is_integral_v<T>) {
    w.Integer(*value);
  } else {
    w.Number(*value);
  }
}

void WriteLocalization(JsonWriter& w, const SlamEvaluation& e, double radius) {
  w.Key("localization").BeginObject();
  w.Key("accuracy").Number(e.accuracy);
  w.Key("evaluated_events").Integer(e.evaluated_events);
  w.Key("correct_events").Integer(e.correct_events);
  w.Key("revisit_accuracy").Number(e.revisit_accuracy);
  w.Key("revisit_events").Integer(e.revisit_events);
  w.Key("radius_m").Number(radius);
  NumberOrNull(w.Key("events_to_converge"), e.events_to_converge);
  // The same figure as revisit_accuracy (slam_evaluation.h), under the name that says what it
  // is, since "revisit" also names the true revisits of "loop_closure".
  w.Key("known_node_accuracy").Number(e.revisit_accuracy);
  w.Key("known_node_events").Integer(e.revisit_events);
  NumberOrNull(w.Key("events_to_converge_on_known_node"), e.events_to_converge_on_known_node);
  // Global localization (mapped_ground_evaluation.h).
  const MappedGroundEvaluation& g = e.mapped_ground;
  w.Key("mapped_ground_events").Integer(g.events_on_ground);
  NumberOrNull(w.Key("first_event_on_mapped_ground"), g.first_event_on_ground);
  NumberOrNull(w.Key("events_to_converge_on_mapped_ground"), g.events_to_converge);
  w.Key("mapped_ground_events_after_convergence").Integer(g.events_after_convergence);
  NumberOrNull(w.Key("mapped_ground_accuracy_after_convergence"), g.accuracy_after_convergence);
  w.EndObject();
}

void WriteLoopClosure(JsonWriter& w, const LoopClosureEvaluation& l) {
  w.Key("loop_closure").BeginObject();
  w.Key("true_revisits").Integer(l.true_revisits);
  w.Key("recognised").Integer(l.recognised);
  NumberOrNull(w.Key("recall"), l.recall);
  w.Key("missed_as_new_node").Integer(l.missed_as_new_node);
  w.Key("missed_into_recent_node").Integer(l.missed_into_recent_node);
  w.Key("merges").Integer(l.merges);
  w.Key("false_merges").Integer(l.false_merges);
  NumberOrNull(w.Key("false_merge_rate"), l.false_merge_rate);
  w.Key("new_nodes").Integer(l.new_nodes);
  w.Key("distinct_places").Integer(l.distinct_places);
  NumberOrNull(w.Key("nodes_per_place"), l.nodes_per_place);
  w.Key("lag_events").Integer(l.options.lag_events);
  w.Key("revisit_radius_m").Number(l.options.revisit_radius);
  w.Key("node_radius_m").Number(l.options.node_radius);
  w.EndObject();
}

}  // namespace

std::string FormatSlamReportJson(const TopoMap& map, const SlamRunSummary& s) {
  JsonWriter w;
  w.BeginObject();
  w.Key("input").String(s.input);
  w.Key("events").Integer(s.events);
  w.Key("nodes").Integer(static_cast<long long>(map.size()));
  w.Key("edges").Integer(static_cast<long long>(map.edges().size()));
  w.Key("loop_closures").Integer(s.loop_closures);
  w.Key("map_writes").Integer(s.map_writes);
  w.Key("frames").Integer(s.frames);
  w.Key("frames_with_scans").Integer(s.frames_with_scans);
  w.Key("frames_with_images").Integer(s.frames_with_images);
  w.Key("ranges_dropped").Integer(s.ranges_dropped);
  if (s.evaluation) {
    WriteLocalization(w, *s.evaluation, s.accuracy_radius);
    w.Key("node_purity").Number(s.evaluation->node_purity);
    w.Key("places").Integer(s.evaluation->places);
    WriteLoopClosure(w, s.evaluation->loop_closure);
  }
  w.Key("relaxations").Integer(s.relaxations);
  if (s.node_pose_error) {
    w.Key("node_pose_error").BeginObject();
    w.Key("nodes").Integer(s.node_pose_error->nodes);
    w.Key("rms_as_made_m").Number(s.node_pose_error->rms_as_made_m);
    w.Key("rms_final_m").Number(s.node_pose_error->rms_final_m);
    w.EndObject();
  }
  w.Key("timing_s").BeginObject();
  for (const auto& [stage, seconds] : s.timings) w.Key(stage).Number(seconds);
  w.EndObject();
  w.EndObject();
  return w.str();
}

namespace {

// "12.5 %", or "n/a" for a share of nothing.
std::string Percent(const std::optional<double>& share) {
  if (!share) return "n/a";
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f %%", 100.0 * *share);
  return text;
}

// "2.40", or "n/a".
std::string Ratio(const std::optional<double>& ratio) {
  if (!ratio) return "n/a";
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", *ratio);
  return text;
}

std::string LocalizationText(const SlamEvaluation& e, double radius) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line),
                "  localization accuracy %.1f %% (%d of %d events within %.1f m)\n",
                100.0 * e.accuracy, e.correct_events, e.evaluated_events, radius);
  out += line;
  std::snprintf(line, sizeof(line),
                "  on known nodes (events that made no node) %.1f %% (%d of %d)\n",
                100.0 * e.revisit_accuracy, e.correct_revisits, e.revisit_events);
  out += line;
  if (e.events_to_converge) {
    std::snprintf(line, sizeof(line), "  converged after %d events\n", *e.events_to_converge);
  } else {
    std::snprintf(line, sizeof(line), "  never converged (no sure and right event)\n");
  }
  out += line;
  if (e.events_to_converge_on_known_node) {
    std::snprintf(line, sizeof(line), "  converged on a known node after %d events\n",
                  *e.events_to_converge_on_known_node);
  } else {
    std::snprintf(line, sizeof(line),
                  "  never converged on a known node (no sure and right event without a new "
                  "node)\n");
  }
  return out + line;
}

std::string MappedGroundText(const MappedGroundEvaluation& g) {
  char line[256];
  if (!g.first_event_on_ground) return "  no event on mapped ground\n";
  if (!g.events_to_converge) {
    std::snprintf(line, sizeof(line),
                  "  on mapped ground (%d events, the first is event %d): never converged\n",
                  g.events_on_ground, *g.first_event_on_ground);
    return line;
  }
  std::snprintf(line, sizeof(line),
                "  on mapped ground (%d events, the first is event %d): converged %d events "
                "after reaching it, then %.1f %% right (%d of %d)\n",
                g.events_on_ground, *g.first_event_on_ground, *g.events_to_converge,
                100.0 * g.accuracy_after_convergence.value_or(0.0), g.correct_after_convergence,
                g.events_after_convergence);
  return line;
}

std::string LoopClosureText(const LoopClosureEvaluation& l) {
  const LoopClosureOptions& o = l.options;
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line), "  loop closing, against events at least %d events back:\n",
                o.lag_events);
  out += line;
  std::snprintf(line, sizeof(line),
                "    true revisits (within %.1f m of one) %d, recognised %d (%s: merged into a "
                "node that holds one within %.1f m)\n",
                o.revisit_radius, l.true_revisits, l.recognised, Percent(l.recall).c_str(),
                o.node_radius);
  out += line;
  std::snprintf(line, sizeof(line),
                "    revisits missed: %d made a new node, %d took a node within %.1f m that only "
                "the last %d events hold (turned round)\n",
                l.missed_as_new_node, l.missed_into_recent_node, o.node_radius, o.lag_events - 1);
  out += line;
  std::snprintf(line, sizeof(line),
                "    merges (into a node that holds one) %d, false %d (%s: all it holds farther "
                "than %.1f m)\n",
                l.merges, l.false_merges, Percent(l.false_merge_rate).c_str(), o.node_radius);
  out += line;
  std::snprintf(line, sizeof(line),
                "    distinct true places (leaders %.1f m apart) %d: %s new nodes per place (%d "
                "new nodes)\n",
                o.revisit_radius, l.distinct_places, Ratio(l.nodes_per_place).c_str(), l.new_nodes);
  return out + line;
}

}  // namespace

std::string FormatSlamReportText(const TopoMap& map, const SlamRunSummary& s) {
  std::string out;
  char line[256];
  // The input apart: a long path would not fit the line buffer.
  out += "topo-slam on " + s.input + "\n";
  std::snprintf(line, sizeof(line),
                "  events %d, map writes %d\n  map: %zu nodes, %zu edges, %d loop closures\n",
                s.events, s.map_writes, map.size(), map.edges().size(), s.loop_closures);
  out += line;
  std::snprintf(line, sizeof(line), "  sensors: %d frames, %d with laser scans, %d with images%s\n",
                s.frames, s.frames_with_scans, s.frames_with_images,
                s.frames_with_images == 0  ? " (no camera: fingerprints from the lasers alone)"
                : s.frames_with_scans == 0 ? " (no laser: fingerprints from the camera alone)"
                                           : "");
  out += line;
  if (s.ranges_dropped > 0) {
    std::snprintf(line, sizeof(line),
                  "  laser ranges dropped as read: %lld (not finite, negative or too far)\n",
                  s.ranges_dropped);
    out += line;
  }
  if (s.evaluation) {
    const SlamEvaluation& e = *s.evaluation;
    out += LocalizationText(e, s.accuracy_radius);
    std::snprintf(line, sizeof(line), "  node purity %.1f %% (%d of %d places)\n",
                  100.0 * e.node_purity, e.pure_places, e.places);
    out += line;
    out += LoopClosureText(e.loop_closure);
    out += MappedGroundText(e.mapped_ground);
    if (s.node_pose_error) {
      std::snprintf(line, sizeof(line),
                    "  node poses against the truth (RMS after the best rigid fit, %d nodes): "
                    "%.2f m as made, %.2f m in the final map (%d relaxations)\n",
                    s.node_pose_error->nodes, s.node_pose_error->rms_as_made_m,
                    s.node_pose_error->rms_final_m, s.relaxations);
      out += line;
    }
  } else {
    out += "  no ground truth: accuracy and purity not measured\n";
  }
  out += "  time per stage:\n";
  for (const auto& [stage, seconds] : s.timings) {
    std::snprintf(line, sizeof(line), "    %-14s %8.3f s\n", stage.c_str(), seconds);
    out += line;
  }
  return out;
}

}  // namespace fp

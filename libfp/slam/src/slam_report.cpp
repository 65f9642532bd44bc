#include "fp/slam/slam_report.h"

#include <cstdio>

#include "fp/common/json_writer.h"

namespace fp {

std::string FormatTraceCsv(const std::vector<EventOutcome>& trace) {
  std::string out =
      "event,time,odom_x,odom_y,odom_phi,best_node,belief,entropy,cost,map_written,new_node,"
      "loop_closure,truth_x,truth_y,truth_phi,truth_room\n";
  char line[512];
  for (const EventOutcome& o : trace) {
    std::snprintf(line, sizeof(line), "%d,%.6f,%.4f,%.4f,%.5f,%d,%.6g,%.6g,%.6g,%d,%d,%d", o.event,
                  o.timestamp, o.odometry.x, o.odometry.y, o.odometry.phi, o.best_node,
                  o.best_belief, o.entropy, o.best_cost, o.map_written ? 1 : 0, o.new_node ? 1 : 0,
                  o.loop_closure ? 1 : 0);
    out += line;
    if (o.truth) {
      std::snprintf(line, sizeof(line), ",%.4f,%.4f,%.5f,%d\n", o.truth->pose.x, o.truth->pose.y,
                    o.truth->pose.phi, o.truth->room);
    } else {
      std::snprintf(line, sizeof(line), ",,,,\n");
    }
    out += line;
  }
  return out;
}

std::string FormatSlamReportJson(const TopoMap& map, const SlamRunSummary& s) {
  JsonWriter w;
  w.BeginObject();
  w.Key("input").String(s.input);
  w.Key("events").Integer(s.events);
  w.Key("nodes").Integer(static_cast<long long>(map.size()));
  w.Key("edges").Integer(static_cast<long long>(map.edges().size()));
  w.Key("loop_closures").Integer(s.loop_closures);
  w.Key("map_writes").Integer(s.map_writes);
  if (s.evaluation) {
    const SlamEvaluation& e = *s.evaluation;
    w.Key("localization").BeginObject();
    w.Key("accuracy").Number(e.accuracy);
    w.Key("evaluated_events").Integer(e.evaluated_events);
    w.Key("correct_events").Integer(e.correct_events);
    w.Key("revisit_accuracy").Number(e.revisit_accuracy);
    w.Key("revisit_events").Integer(e.revisit_events);
    w.Key("radius_m").Number(s.accuracy_radius);
    w.Key("events_to_converge");
    if (e.events_to_converge) {
      w.Integer(*e.events_to_converge);
    } else {
      w.Null();
    }
    w.EndObject();
    w.Key("node_purity").Number(e.node_purity);
    w.Key("places").Integer(e.places);
  }
  w.Key("timing_s").BeginObject();
  for (const auto& [stage, seconds] : s.timings) w.Key(stage).Number(seconds);
  w.EndObject();
  w.EndObject();
  return w.str();
}

std::string FormatSlamReportText(const TopoMap& map, const SlamRunSummary& s) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line),
                "topo-slam on %s\n  events %d, map writes %d\n  map: %zu nodes, %zu edges, %d "
                "loop closures\n",
                s.input.c_str(), s.events, s.map_writes, map.size(), map.edges().size(),
                s.loop_closures);
  out += line;
  if (s.evaluation) {
    const SlamEvaluation& e = *s.evaluation;
    std::snprintf(line, sizeof(line),
                  "  localization accuracy %.1f %% (%d of %d events within %.1f m)\n",
                  100.0 * e.accuracy, e.correct_events, e.evaluated_events, s.accuracy_radius);
    out += line;
    std::snprintf(line, sizeof(line),
                  "  on revisits (events that made no node) %.1f %% (%d of %d)\n",
                  100.0 * e.revisit_accuracy, e.correct_revisits, e.revisit_events);
    out += line;
    if (e.events_to_converge) {
      std::snprintf(line, sizeof(line), "  converged after %d events\n", *e.events_to_converge);
    } else {
      std::snprintf(line, sizeof(line), "  never converged (no sure and right event)\n");
    }
    out += line;
    std::snprintf(line, sizeof(line), "  node purity %.1f %% (%d of %d places)\n",
                  100.0 * e.node_purity, e.pure_places, e.places);
    out += line;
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

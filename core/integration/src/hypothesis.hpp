#pragma once
// Internal: one map hypothesis and how it explains the next corner (docs/place-integration.md).
#include <string>
#include <vector>

#include "routegraph/integration/integrator.hpp"

namespace routegraph::integration::detail {

using model::Vec2;

struct Place {
  Vec2 pos{0.0, 0.0};   // metres, map frame (= odometry frame of the drive, re-anchored)
  double weight = 1.0;  // observations averaged into pos (seed places start heavier)
  std::string id;       // seed id, empty for grown places (named when the graph is made)
  bool dead_end = false;  // made where the robot turned around: cannot be passed straight
};

struct Edge {
  int a = 0, b = 0;           // place indices, a < b
  double length = 0.0;        // metres, averaged
  double weight = 1.0;        // observations averaged into length
  double width = 0.0;         // metres, averaged; 0 = unknown
  double width_weight = 0.0;
  std::string id;             // seed id, empty for grown corridors
};

struct Visit {
  double odometer = 0.0;  // metres driven at the visit
  int place = 0;
};

/// What a confirmed corner tells, in the drive's odometry frame.
struct CornerEvent {
  std::size_t index = 0;
  Vec2 odom{0.0, 0.0};     // metres, corner position
  double angle_deg = 0.0;  // turn at the corner, + = left
  double odometer = 0.0;   // metres driven at the corner
  Vec2 prev_odom{0.0, 0.0};  // metres, the previous corner (= odom for the first)
  double length = 0.0;     // metres, straight distance from the previous corner (0 for the first)
  double width = 0.0;      // metres, median corridor width on the incoming segment; 0 = unknown
  bool first = false;
};

/// How one corner was explained (the recent ones, for matching corner sequences).
struct Step {
  std::size_t corner = 0;  // CornerEvent::index
  int place = -1;          // place at the corner, -1 for a U-turn in a corridor
  double length = 0.0;     // metres, the incoming segment
  double angle_deg = 0.0;  // turn at the corner
  // The corner made a new place, straight from the previous step's place (no place passed on
  // the way, no corridor split): a candidate for being re-explained by a known path.
  bool fresh = false;
};

struct Hypothesis {
  std::vector<Place> places;
  std::vector<Edge> edges;
  std::vector<Visit> visits;      // in odometer order
  std::vector<std::size_t> closures;  // corner indices explained by a known place
  double log_weight = 0.0;
  double phi = 0.0;               // radians: map = R(phi) * odom + shift
  Vec2 shift{0.0, 0.0};
  int last = -1;                  // place where the current segment started (or before a U-turn)
  bool loose = true;              // the segment started at no place (drive start, U-turn point)
  Vec2 start{0.0, 0.0};           // map position where the current segment started
  double drift_m = 0.0;           // metres driven since the last closure (or the start)
  // The drive's first segment runs from its start (no place) to the first place, `stub`: the
  // corridor it lies on goes on beyond the start, towards a place not seen yet (-1: none).
  int stub = -1;
  Vec2 stub_dir{0.0, 0.0};        // unit vector from the stub place towards the start
  double stub_m = 0.0;            // metres from the stub place to the start

  std::vector<Step> steps;        // the last few corners' explanations, oldest first

  Vec2 to_map(const Vec2& odom) const;
  int find_edge(int a, int b) const;  // index or -1
};

// Shared by the explanations (hypothesis.cpp) and the sequence closure (sequence.cpp).
double wrap_deg(double a);                     // degrees into [-180, 180)
double direction_deg(const Vec2& v);           // degrees, atan2
Vec2 rotate(const Vec2& v, double phi);        // by phi radians
/// The localizer's length fit: measured vs expected corridor length (metres), (0, 1].
double length_fit(const IntegratorOptions& o, double measured, double expected);
/// The localizer's angle fit between two directions or turns (degrees), (0, 1].
double angle_fit(const IntegratorOptions& o, double a_deg, double b_deg);
/// Adds a corridor a-b measured `length` metres (width 0 = unknown), or averages into it.
void add_link(Hypothesis& h, int a, int b, double length, double width);
/// Appends `h` to `out` with log(factor) added to its log weight.
void push(std::vector<Hypothesis>& out, Hypothesis&& h, double factor);
/// Records how `h` explained `corner` in h.steps (keeps the last few).
void add_step(Hypothesis& h, const CornerEvent& corner, int place, bool fresh);

/// The sequence closure: if the last corners of `h`, new places made one after the other, fit
/// one path of known corridors much better than any other (the localizer's length and angle
/// fits, IntegratorOptions::sequence_*), the branch in which they are that path: the new places
/// merged into the known ones, corners re-assigned, the map re-anchored at the last. Appended
/// to `out`; nothing if no path is clear enough.
void sequence_closure(const Hypothesis& h, const CornerEvent& corner, const IntegratorOptions& options,
                      std::vector<Hypothesis>& out);

/// Every way `h` can explain `corner`, each with its log weight updated (not normalised).
std::vector<Hypothesis> branch(const Hypothesis& h, const CornerEvent& corner, const IntegratorOptions& options);

}  // namespace routegraph::integration::detail

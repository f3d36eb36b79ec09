#pragma once
// The planned policies' tuning, shared by the two halves of PlannedRefocus (planned_refocus.cpp:
// planning and moves; planned_refocus_pause.cpp: pause-and-adjust). Private to those files.
#include <cstdint>
#include <cstdio>
#include <string>

namespace lf::planned {


// The 8SMC1's factory ramps (docs/rig.md), used while the Z ramps are not calibrated.
constexpr double kFactoryAccelMmS2 = 5.0;
constexpr double kFactoryDecelMmS2 = 10.0;
// Thesis 5.6.6: full-step moves up to this long gave no visible artifact (0.5 px).
constexpr double kThesisFreeMoveMm = 5.0;
constexpr double kVisibleArtifactPx = 0.5;
// The planner's grid. Rest heights every 0.1 mm: at most 0.05 mm from any height, far inside
// the depth of field. Moves start on knots kKnotTicks control ticks apart; since the plan is made
// again at the tick its first move is due, that move still starts on the right tick, and the
// coarser grid only shapes the later moves, which are planned again before they start. One line
// per tick scores the plan (0.2 mm of scan at normal speed, finer than the 2.2 mm spot resolves).
constexpr double kZStepMm = 0.1;
constexpr int kKnotTicks = 2;
// Planning looks no further ahead than this (the laser's lead is 6.5 s at the slowest scan).
constexpr double kMaxHorizonS = 10.0;
// pause-and-adjust: the camera line stops this far before an edge; edges are looked for from this
// far before the first line the plan leaves out of focus to this far after the last, and placed
// again this far around where they were found, on a grid this fine.
constexpr double kPauseMarginMm = 0.05;
// pause-and-adjust backs X up by this many times the distance it needs to reach the scan speed.
constexpr double kRunUpFactor = 2.0;
constexpr double kEdgeSearchMm = 3.0;
constexpr double kEdgeGridMm = 0.05;
constexpr double kRampMm = 6.0;  // the widest ramp a step becomes (step_sharpening.h)
// Where the narrow median differs from the wide one by more than this, the wide one blurs an edge.
constexpr double kEdgeDisagreementMm = 1.0;
// The height after an edge is the median of the map over this stretch.
constexpr double kAfterEdgeMm = 1.5;
// What a move must gain in the plan's sum of squared defocus over its lines (one per tick): 0.3
// mm^2 is, e.g., 0.1 mm less defocus over 30 lines of 0.1 mm. Without it the plan chases every
// 0.1 mm, and the many small moves, a few tenths of a second apart, shake the camera visibly.
constexpr double kMoveCostMm2 = 0.3;
// What a line out of the depth of field costs in the plan's sum of squares. A plan maximises the
// lines in focus first, but not at any price: on lego's 18 mm drop, which Z can follow only
// slowly, a plan that rises to the top of the depth of field before descending may keep a line
// more on the top in focus than one that descends at once, and reach the table seconds later
// (RMS defocus 3.0 mm against 2.1).
// 200 mm^2 is, e.g., 1 mm more defocus on each of 200 lines (6 mm of scan at normal speed).
constexpr double kMissCostMm2 = 200.0;
// Re-plans allowed per plan to keep the forecast shake below max_vibration_px.
constexpr int kMaxVibrationReplans = 3;
// Without a move due, the plan is made again after this long: new readings extend the map by one
// tick's travel each, and a step appears at its far end.
constexpr double kReplanS = 0.5;
// A move with less than this left runs to its end: the plan after it comes soon enough, and
// cutting it short would only add a stop.
constexpr double kMinRetargetLeftS = 0.5;
// What cutting a move short must gain in the plan's cost: a line out of the depth of field.
constexpr double kRetargetGainMm2 = kMissCostMm2;
// How far past the map's end a plan extends, the surface held at its last height. Long enough
// that a move longer than the lead is started (the planner scores a move the plan's end cuts off
// against the last surface), short enough that an assumed plateau does not outweigh the lines the
// map shows: at high speed the lead is 2.2 s, and a 4 s tail made the plans commit to climbs the
// surface had left by the time they ended (tuning terrain set, scenes/README.md: 1 s keeps 61.3 %
// in DOF on average at high speed against 60.0 % with 4 s and 60.4 % with none).
constexpr double kTailS = 1.0;
// pause-and-adjust keeps the longer tail: it stops X where the plan leaves lines out of focus,
// and after a slope steeper than Z follows those lines lie past the slope's end, for as long as Z
// then takes to get there (the table after the stone's flank at high speed: 1.5 s). With the 1 s
// tail they are beyond the plan and the stop is never made (stone at high speed: 75.5 % in DOF
// against 91.9 % with the stop).
constexpr double kPauseTailS = 4.0;
// The longest move a plan tries (18 mm at 3.5 mm/s).
constexpr double kMaxMoveS = 6.0;
// Travel check resolution along the map.
constexpr double kTravelCheckMm = 0.2;
// A move is taken as over when the stage reports this close to its target without moving.
constexpr std::int64_t kArrivedCounts = 3;

inline std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace lf::planned

#include "lf/core/step_sharpening.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lf/core/line_fit.h"
#include "lf/core/mixed_rise_fit.h"

namespace lf {
namespace {

constexpr double kSteepSlope = 1.0;  // mm of height per mm of scan (45 deg)
constexpr double kFootprintMm = 6.0;
constexpr double kMinStepMm = 1.0;
constexpr double kFlatMm = 0.05;  // changes this small (sensor noise) do not break a stretch
// steep_parts: the window over which a run's slope is judged, and the slope below which its ends
// are a slope of the surface rather than the spot-blurred step (the random surfaces' and the
// arm's slopes are at most 0.3).
constexpr double kSlopeWindowMm = 0.5;
constexpr double kGentleSlope = 0.5;
// Where in the ramp the step is, as a fraction of its height (see the header).
constexpr double kRiseFraction = 0.9;
constexpr double kFallFraction = 0.5;
// place_rises: readings whose beam crossed the top's height this close to the sharpened edge,
// between this fraction of the step and 1 minus it, place the edge; a line through them is
// trusted with at least kMinRiseReadings of them.
constexpr double kRiseSearchMm = 2.5;
constexpr double kRiseFitFrom = 0.2;
constexpr std::size_t kMinRiseReadings = 2;
// The readings fit_mixed_rise is given: those within kMixedFitMm of half-way (the climb is some
// 1.3 mm either side of the edge, which may lie 0.45 mm from half-way; a few readings on each
// flat pin its ends); it may move the edge by kMaxMixedShiftMm (a reflectance ratio of 4 moves
// it by 0.45 mm).
constexpr double kMixedFitMm = 2.2;
constexpr double kMaxMixedShiftMm = 0.5;
// sharpen_vertical_falls: readings between this fraction of a fall and 1 minus it, at least
// kMinFaceReadings of them, all within kFaceSpanMm along the scan, are a vertical face.
constexpr double kFaceFrom = 0.2;
constexpr std::size_t kMinFaceReadings = 2;
constexpr double kFaceSpanMm = 0.5;

// Two rises whose ramps meet within a step's width are one step unless a ledge parts them: the map
// level (within kLedgeLevelMm) over kMinLedgeMm, with at least kMinLedgeReadings readings at
// that level on it. A reading that mixes two sides changes as the spot moves, so several at one
// height are on the ledge itself. The median alone is no test: at high speed one mixed reading
// can hold it level for 1.7 mm of a single step's ramp (lego's 9 mm step).
constexpr double kMinLedgeMm = 1.2;
constexpr double kLedgeLevelMm = 0.1;
constexpr std::size_t kMinLedgeReadings = 3;

struct Stretch {
  std::size_t begin, end;  ///< f[begin] to f[end]: one monotonic run, without its flat end
};

// The monotonic stretch that starts at i, if f changes there; else {i, i}.
Stretch stretch_at(const std::vector<double>& f, std::size_t i) {
  const double d0 = f[i + 1] - f[i];
  if (std::abs(d0) < kFlatMm) return {i, i};
  std::size_t j = i + 1;
  while (j + 1 < f.size() && (f[j + 1] - f[j]) * (d0 > 0 ? 1 : -1) > -kFlatMm) ++j;
  while (j > i + 1 && std::abs(f[j] - f[j - 1]) < kFlatMm) --j;
  return {i, j};
}

// The first of the readings (sorted by position) at or past s_mm.
std::vector<HeightReading>::const_iterator first_reading_from(
    const std::vector<HeightReading>& readings, double s_mm) {
  return std::lower_bound(readings.begin(), readings.end(), s_mm,
                          [](const HeightReading& r, double s) { return r.s_mm < s; });
}

// Whether cells from..to of the map hold a ledge (see kMinLedgeMm).
bool holds_ledge(const MapCells& map, std::size_t from, std::size_t to) {
  const std::vector<double>& f = map.height_mm;
  const auto w = static_cast<std::size_t>(std::ceil(kMinLedgeMm / map.ds_mm - 1e-9));
  to = std::min(to, f.size() - 1);
  for (std::size_t a = from; a + w <= to; ++a) {
    const auto first = f.begin() + static_cast<std::ptrdiff_t>(a);
    const auto [lo, hi] = std::minmax_element(first, first + static_cast<std::ptrdiff_t>(w + 1));
    if (*hi - *lo > kLedgeLevelMm) continue;
    const double level = 0.5 * (*lo + *hi);
    const double end_mm = map.s_mm(a + w);
    std::size_t on_it = 0;
    for (auto r = first_reading_from(map.readings, map.s_mm(a));
         r != map.readings.end() && r->s_mm <= end_mm; ++r) {
      if (std::abs(r->height_mm - level) <= kLedgeLevelMm) ++on_it;
    }
    if (on_it >= kMinLedgeReadings) return true;
  }
  return false;
}

// A ramp narrow and steep enough to be a step seen through the spot.
bool step_like(const std::vector<double>& f, Stretch st, double ds_mm) {
  const double change = std::abs(f[st.end] - f[st.begin]);
  const double width_mm = static_cast<double>(st.end - st.begin) * ds_mm;
  return change >= kMinStepMm && width_mm <= kFootprintMm && change / width_mm > kSteepSlope;
}

// A monotonic run may start on a gentle slope or a flat (changes below kFlatMm do not end it) and
// end in a rise: a slope leading up to a step is one run, too wide to be step_like. So may a rise
// go on into a gentle one (a bump on the top), where the map's median staircase can climb as fast
// as the test below for half a millimetre. The steps are the run's steep parts: the stretches
// where it climbs faster than kGentleSlope over kSlopeWindowMm, those closer than the spot joined
// (changes that close are parts of one step) unless a ledge parts them.
std::vector<Stretch> steep_parts(const MapCells& map, Stretch st) {
  const std::vector<double>& f = map.height_mm;
  const double ds_mm = map.ds_mm;
  const auto w = static_cast<std::size_t>(std::max(1.0, std::round(kSlopeWindowMm / ds_mm)));
  if (st.end - st.begin < w) return {st};
  const double min_change = kGentleSlope * static_cast<double>(w) * ds_mm;
  const auto join = static_cast<std::size_t>(std::round(kSpotDiameterMm / ds_mm));
  std::vector<Stretch> parts;
  for (std::size_t k = st.begin; k + w <= st.end; ++k) {
    if (!(std::abs(f[k + w] - f[k]) > min_change)) continue;
    if (!parts.empty() && k <= parts.back().end + join &&
        !holds_ledge(map, parts.back().end - w, k + w)) {
      parts.back().end = k + w;
    } else {
      parts.push_back({k, k + w});
    }
  }
  return parts;
}

// Calls visit(stretch) for every stretch along f, in order; visit may change the cells inside it.
template <class Visit>
void for_each_stretch(std::vector<double>& f, Visit&& visit) {
  std::size_t i = 0;
  while (i + 1 < f.size()) {
    const Stretch st = stretch_at(f, i);
    if (st.end == i) {
      ++i;
      continue;
    }
    visit(st);
    i = st.end;
  }
}

// Cells strictly inside the stretch become its lower or upper side, split where f crosses at.
void split(std::vector<double>& f, Stretch st, double at) {
  const double lower = std::min(f[st.begin], f[st.end]), upper = std::max(f[st.begin], f[st.end]);
  for (std::size_t k = st.begin + 1; k < st.end; ++k) f[k] = f[k] >= at ? upper : lower;
}

}  // namespace

void sharpen_steps(MapCells& map, SharpenRamps which) {
  std::vector<double>& f = map.height_mm;
  const double ds_mm = map.ds_mm;
  const auto sharpen_if_step = [&](Stretch st) {
    if (!step_like(f, st, ds_mm)) return;
    const double low = f[st.begin], high = f[st.end];
    const double fraction = high > low ? kRiseFraction : kFallFraction;
    split(f, st, std::min(low, high) + fraction * std::abs(high - low));
  };
  for_each_stretch(f, [&](Stretch st) {
    const bool rise = f[st.end] > f[st.begin];
    if (!rise && which == SharpenRamps::kRises) return;
    // A rise between gentle slopes: the slopes are real, the steep parts are the steps. So are
    // they where a ledge parts two steps whose ramps meet.
    if ((rise && !step_like(f, st, ds_mm)) || holds_ledge(map, st.begin, st.end)) {
      for (const Stretch part : steep_parts(map, st)) sharpen_if_step(part);
      return;
    }
    sharpen_if_step(st);
  });
}

void sharpen_vertical_falls(MapCells& map, double blur_mm) {
  std::vector<double>& f = map.height_mm;
  const double from_mm = map.from_mm, ds_mm = map.ds_mm;
  const std::vector<HeightReading>& readings = map.readings;
  for_each_stretch(f, [&](Stretch st) {
    const double high = f[st.begin], low = f[st.end];
    if (!(low < high) || !step_like(f, st, ds_mm)) return;
    const double s0 = from_mm + static_cast<double>(st.begin) * ds_mm;
    const double s1 = from_mm + static_cast<double>(st.end) * ds_mm;
    std::vector<double> face_s;
    for (auto r = first_reading_from(readings, s0); r != readings.end() && r->s_mm <= s1; ++r) {
      const double down = (high - r->height_mm) / (high - low);
      if (down >= kFaceFrom && down <= 1.0 - kFaceFrom) face_s.push_back(r->s_mm);
    }
    if (face_s.size() < kMinFaceReadings) return;
    const auto [first, last] = std::minmax_element(face_s.begin(), face_s.end());
    if (*last - *first > kFaceSpanMm) return;
    const auto mid = face_s.begin() + static_cast<std::ptrdiff_t>(face_s.size() / 2);
    std::nth_element(face_s.begin(), mid, face_s.end());
    const double face = *mid;
    // Only the blur around the face is put back: the stretch may run on over other shapes (a
    // stud before the fall) that are real.
    const auto cell_at = [&](double s) {
      const double k = std::round((s - from_mm) / ds_mm);
      return static_cast<std::size_t>(
          std::clamp(k, static_cast<double>(st.begin), static_cast<double>(st.end)));
    };
    const std::size_t before = cell_at(face - blur_mm), after = cell_at(face + blur_mm);
    const double top = f[before], floor = f[after];
    for (std::size_t k = before + 1; k < after; ++k) {
      f[k] = from_mm + static_cast<double>(k) * ds_mm < face ? top : floor;
    }
  });
}

namespace {

std::optional<double> shadowed_edge_mm(double near_mm, double low_mm, double top_mm,
                                       const std::vector<HeightReading>& readings,
                                       double tan_tilt) {
  const double span_mm = kRiseSearchMm + (top_mm - low_mm) * tan_tilt;
  std::vector<double> u_mm, fraction;
  for (auto r = first_reading_from(readings, near_mm - span_mm);
       r != readings.end() && r->s_mm <= near_mm + span_mm; ++r) {
    const double f = (r->height_mm - low_mm) / (top_mm - low_mm);
    const double u = r->s_mm + (top_mm - r->height_mm) * tan_tilt;
    if (f < kRiseFitFrom || f > 1.0 - kRiseFitFrom || std::abs(u - near_mm) > kRiseSearchMm) {
      continue;
    }
    u_mm.push_back(u);
    fraction.push_back(f);
  }
  if (u_mm.size() < kMinRiseReadings) return std::nullopt;
  const auto line = fit_line(u_mm, fraction);
  if (!line || !(line->slope > 0.0)) return std::nullopt;
  const double half_way_mm = line->x_at(0.5);
  // Half-way is the edge only where the two sides reflect alike; the whole climb, with the flats
  // at its ends, tells how they differ (mixed_rise_fit.h).
  const double sigma_mm = 0.25 * kSpotDiameterMm * std::sqrt(1.0 + tan_tilt * tan_tilt);
  const auto fit_at = [&](double top_level_mm) {
    std::vector<double> mixed_u_mm, mixed_height_mm;
    for (auto r = first_reading_from(readings, half_way_mm - kMixedFitMm - span_mm);
         r != readings.end() && r->s_mm <= half_way_mm + kMixedFitMm; ++r) {
      const double u = r->s_mm + (top_level_mm - r->height_mm) * tan_tilt;
      if (std::abs(u - half_way_mm) > kMixedFitMm) continue;
      mixed_u_mm.push_back(u);
      mixed_height_mm.push_back(r->height_mm);
    }
    return fit_mixed_rise(mixed_u_mm, mixed_height_mm, {half_way_mm, low_mm, top_mm, sigma_mm});
  };
  // Where the beam crossed the top's height depends on that height, which the map has a little
  // low next to the edge: once fitted, the readings are placed again with the fitted top.
  auto mixed = fit_at(top_mm);
  if (mixed) mixed = fit_at(mixed->top_mm);
  if (mixed && std::abs(mixed->edge_mm - half_way_mm) <= kMaxMixedShiftMm) return mixed->edge_mm;
  return half_way_mm;
}

}  // namespace

void place_rises(MapCells& map, double tan_tilt) {
  std::vector<double>& f = map.height_mm;
  const double from_mm = map.from_mm, ds_mm = map.ds_mm;
  const std::vector<HeightReading>& readings = map.readings;
  for (std::size_t k = 0; k + 1 < f.size(); ++k) {
    const double low = f[k], high = f[k + 1];
    if (!(high - low >= kMinStepMm)) continue;
    // The flat sides sharpen_steps made: the edge may move only within them.
    std::size_t lo = k, hi = k + 1;
    while (lo > 0 && f[lo - 1] == low) --lo;
    while (hi + 1 < f.size() && f[hi + 1] == high) ++hi;
    // A ledge narrower than the spot is not resolved by it: readings on it are mixes with the
    // sides, and the map's median can show one ramp as two rises with a ledge between (sparse
    // readings at high speed). The rises are one step for the readings to place.
    double top = high;
    const auto within_spot = [&](std::size_t i) {
      return static_cast<double>(i - k) * ds_mm < kSpotDiameterMm;
    };
    for (;;) {
      std::size_t next = hi + 1;  // past the ledge: cells within a step of its height
      while (next < f.size() && within_spot(next) && std::abs(f[next] - top) < kMinStepMm) ++next;
      if (next >= f.size() || !within_spot(next) || f[next] - top < kMinStepMm) break;
      top = f[next];
      hi = next;
      while (hi + 1 < f.size() && f[hi + 1] == top) ++hi;
    }
    const double edge_s = from_mm + (static_cast<double>(k) + 0.5) * ds_mm;
    // The first cell on the top: the first whose centre lies past the edge the readings give;
    // without enough of them part-way up, where sharpen_steps put it.
    std::size_t first_top = k + 1;
    if (const auto placed = shadowed_edge_mm(edge_s, low, top, readings, tan_tilt)) {
      const double cell = std::ceil((*placed - from_mm) / ds_mm - 1e-9);
      first_top = static_cast<std::size_t>(
          std::clamp(cell, static_cast<double>(lo + 1), static_cast<double>(hi)));
    }
    for (std::size_t i = lo; i <= hi; ++i) f[i] = i < first_top ? low : top;
    k = hi - 1;
  }
}

}  // namespace lf

#include "cli_args.h"
#include "compare_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lf/log/event_format.h"

namespace lf::app {
namespace {

using M = sim::RunMetrics;

// The main table: a few metrics, each with its printf format and scale (100 for percentages).
struct Column {
  const char* header;
  std::optional<RunMetricField> metric;  ///< nullopt: the ratio to the oracle
  const char* format;
  double scale;
};
const Column kMainColumns[] = {
    {"in DOF track %", &M::in_dof_track, "%.1f", 100.0},
    {"vs oracle %", std::nullopt, "%.1f", 100.0},
    {"in DOF line %", &M::in_dof_line, "%.1f", 100.0},
    {"RMS mm", &M::rms_defocus_mm, "%.3f", 1.0},
    {"max mm", &M::max_defocus_mm, "%.2f", 1.0},
    {"longest out mm", &M::longest_out_of_focus_mm, "%.2f", 1.0},
    {"sharpness", &M::sharpness_ratio, "%.3f", 1.0},
    {"distortion px", &M::rms_distortion_px, "%.2f", 1.0},
    {"jitter lines", &M::artifact_lines, "%.0f", 1.0},
    {"moves", &M::adjustments, "%.0f", 1.0},
    {"stopped s", &M::pause_time_s, "%.1f", 1.0},
};

std::string cell(const CompareRow& r, const Column& c) {
  if (!c.metric) {
    return r.in_dof_vs_oracle ? fmt(c.format, *r.in_dof_vs_oracle * c.scale) : "-";
  }
  if (r.runs == 0) return "failed";
  const MeanSpread& v = r.values[tabulated_index(*c.metric)];
  std::string s = fmt(c.format, v.mean * c.scale);
  if (r.runs > 1) s += " ±" + fmt(c.format, v.sd * c.scale);
  return s;
}

std::vector<std::vector<std::string>> main_table(const std::vector<CompareRow>& rows) {
  std::vector<std::vector<std::string>> t;
  std::vector<std::string> head{"scene", "speed", "controller"};
  for (const auto& c : kMainColumns) head.emplace_back(c.header);
  t.push_back(head);
  for (const auto& r : rows) {
    std::vector<std::string> line{r.scene, r.speed, r.controller};
    for (const auto& c : kMainColumns) line.push_back(cell(r, c));
    t.push_back(std::move(line));
  }
  return t;
}

std::string markdown(const std::vector<std::vector<std::string>>& t) {
  std::string out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    out += "|";
    for (const auto& c : t[i]) out += " " + c + " |";
    out += "\n";
    if (i == 0) {
      out += "|";
      for (std::size_t k = 0; k < t[i].size(); ++k) out += k < 3 ? "---|" : "---:|";
      out += "\n";
    }
  }
  return out;
}

}  // namespace

std::vector<CompareRow> summarise(const std::vector<CompareResult>& results,
                                  const std::vector<std::string>& scene_names,
                                  const std::vector<std::string>& speeds,
                                  const std::vector<std::string>& controllers) {
  const auto metrics = tabulated_run_metrics();
  std::vector<CompareRow> rows;
  for (std::size_t s = 0; s < scene_names.size(); ++s) {
    for (const auto& speed : speeds) {
      const std::size_t first = rows.size();
      for (const auto& controller : controllers) {
        CompareRow row{scene_names[s], speed, controller, 0, 0, {}, std::nullopt};
        std::vector<const sim::RunMetrics*> runs;
        for (const auto& r : results) {
          if (r.job.scene != s || r.job.speed != speed || r.job.controller != controller) continue;
          if (r.ok) {
            runs.push_back(&r.metrics);
          } else {
            ++row.failed;
          }
        }
        row.runs = static_cast<int>(runs.size());
        for (const auto& m : metrics) {
          MeanSpread v;
          for (const auto* run : runs) v.mean += m.value(*run);
          if (!runs.empty()) v.mean /= static_cast<double>(runs.size());
          if (runs.size() > 1) {
            double ss = 0.0;
            for (const auto* run : runs) ss += (m.value(*run) - v.mean) * (m.value(*run) - v.mean);
            v.sd = std::sqrt(ss / static_cast<double>(runs.size() - 1));
          }
          row.values.push_back(v);
        }
        rows.push_back(std::move(row));
      }
      // Ratios to the oracle of this scene and speed.
      const std::size_t track = tabulated_index(&M::in_dof_track);
      for (std::size_t i = first; i < rows.size(); ++i) {
        if (rows[i].controller != "oracle" || rows[i].runs == 0) continue;
        const double limit = rows[i].values[track].mean;
        if (!(limit > 0)) break;
        for (std::size_t k = first; k < rows.size(); ++k) {
          if (rows[k].runs > 0) rows[k].in_dof_vs_oracle = rows[k].values[track].mean / limit;
        }
        break;
      }
    }
  }
  return rows;
}

std::string compare_csv(const std::vector<CompareRow>& rows) {
  std::string out = "scene,speed,controller,runs,failed";
  for (const auto& m : tabulated_run_metrics()) {
    const std::string name(m.name);
    out += "," + name + "_mean," + name + "_sd";
  }
  out += ",in_dof_track_vs_oracle\n";
  for (const auto& r : rows) {
    out += r.scene + "," + r.speed + "," + r.controller + "," + std::to_string(r.runs) + "," +
           std::to_string(r.failed);
    for (const auto& v : r.values) {
      out += ',';
      if (r.runs > 0) out += format_number(v.mean);
      out += ',';
      if (r.runs > 0) out += format_number(v.sd);
    }
    out += ',';
    if (r.in_dof_vs_oracle) out += format_number(*r.in_dof_vs_oracle);
    out += '\n';
  }
  return out;
}

std::string compare_markdown(const std::vector<CompareRow>& rows, const std::string& title) {
  std::string out = "# " + title + "\n\n";
  out +=
      "In DOF: fraction of camera lines whose laser-track pixel is within the depth of field "
      "(track) and of all pixels (line). vs oracle: the track fraction over the oracle's, the "
      "physical limit of the same scene and speed. Mean ± sample standard deviation over the "
      "seeds where there are several.\n\n";
  out += markdown(main_table(rows));
  for (const auto& note : above_oracle_notes(rows)) out += "\nNote: " + note + ".\n";
  out += "\n## Every metric\n\n";
  std::vector<std::vector<std::string>> t;
  std::vector<std::string> head{"scene", "speed", "controller"};
  for (const auto& m : tabulated_run_metrics()) {
    head.push_back(std::string(m.name) +
                   (m.unit.empty() ? std::string() : " (" + std::string(m.unit) + ")"));
  }
  t.push_back(head);
  for (const auto& r : rows) {
    std::vector<std::string> line{r.scene, r.speed, r.controller};
    for (const auto& v : r.values) {
      if (r.runs == 0) {
        line.emplace_back("failed");
        continue;
      }
      std::string s = fmt("%.4g", v.mean);
      if (r.runs > 1) s += " ± " + fmt("%.2g", v.sd);
      line.push_back(s);
    }
    t.push_back(std::move(line));
  }
  out += markdown(t);
  return out;
}

std::vector<std::string> above_oracle_notes(const std::vector<CompareRow>& rows) {
  std::vector<std::string> out;
  const std::size_t jitter = tabulated_index(&M::artifact_lines);
  const std::size_t pause = tabulated_index(&M::pause_time_s);
  for (const auto& r : rows) {
    // Above by more than the table's rounding shows.
    if (r.controller == "oracle" || !r.in_dof_vs_oracle || *r.in_dof_vs_oracle < 1.0005) continue;
    std::string note = r.controller + " on " + r.scene + " at " + r.speed +
                       " speed is above the oracle (" + fmt("%.1f", *r.in_dof_vs_oracle * 100.0) +
                       " %): ";
    const auto oracle = std::find_if(rows.begin(), rows.end(), [&](const CompareRow& o) {
      return o.controller == "oracle" && o.scene == r.scene && o.speed == r.speed;
    });
    if (r.values[pause].mean > 0.0) {
      note += "it stops X where Z cannot follow (" + fmt("%.1f", r.values[pause].mean) +
              " s stopped), which the oracle, scanning without a stop, does not";
    } else if (oracle != rows.end() && oracle->values[jitter].mean == 0.0 &&
               r.values[jitter].mean > 0.0) {
      note += "it shakes the camera (" + fmt("%.0f", r.values[jitter].mean) +
              " jitter lines), which the oracle is kept from";
    } else {
      note +=
          "the oracle is the best of the trajectories its search tries (complete moves started "
          "on a knot grid and, under --no-vibration-artifacts, each rule's best plan on "
          "full-step moves, kept if its replay is still), and this run took one it does not try";
    }
    out.push_back(std::move(note));
  }
  return out;
}

std::string compare_console(const std::vector<CompareRow>& rows) {
  const auto t = main_table(rows);
  std::vector<std::size_t> width(t.front().size(), 0);
  // Width in characters, counting the 2-byte UTF-8 "±" as one.
  auto chars = [](const std::string& s) {
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  for (const auto& line : t) {
    for (std::size_t i = 0; i < line.size(); ++i) width[i] = std::max(width[i], chars(line[i]));
  }
  std::string out;
  for (const auto& line : t) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      const std::string pad(width[i] - chars(line[i]), ' ');
      out += i < 3 ? line[i] + pad : pad + line[i];
      out += i + 1 < line.size() ? "  " : "\n";
    }
  }
  return out;
}

}  // namespace lf::app

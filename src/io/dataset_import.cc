#include "io/dataset_import.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "core/error.h"
#include "io/dataset_io.h"
#include "io/files.h"
#include "world/visibility.h"

namespace evoball::io {
namespace {

using vision::Category;

std::vector<std::string> SplitFields(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view f = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t')) f.remove_suffix(1);
    out.emplace_back(f);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// The labels.csv columns, in their order.
const std::vector<std::string>& LabelColumns() {
  static const std::vector<std::string> columns = [] {
    std::string header = LabelsCsv({});
    header.pop_back();
    return SplitFields(header);
  }();
  return columns;
}

bool IsLabelColumn(const std::string& name) {
  const auto& c = LabelColumns();
  return std::find(c.begin(), c.end(), name) != c.end();
}

// A pixel column "p<k>": k, else -1.
int PixelColumn(const std::string& name) {
  if (name.size() < 2 || name[0] != 'p') return -1;
  int k = -1;
  const auto [p, ec] = std::from_chars(name.data() + 1, name.data() + name.size(), k);
  if (ec != std::errc() || p != name.data() + name.size() || k < 0) return -1;
  if (name.size() > 2 && name[1] == '0') return -1;
  return k;
}

// The layout of a header: which field holds which label column and where the pixels are.
struct Layout {
  std::vector<std::string> labels;  // canonical labels.csv names, one per label field
  std::vector<int> label_fields;    // field index of each
  int first_pixel = -1;             // field of p0 (-1: none)
  int pixels = 0;                   // pixel columns
  std::size_t fields = 0;           // fields per row
};

Layout ReadHeader(const std::string& file, const std::string& header, bool want_pixels) {
  Layout l;
  const std::vector<std::string> names = SplitFields(header);
  l.fields = names.size();
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& raw = names[i];
    const std::string name = raw == "label" ? "category" : raw;
    if (name.empty()) throw InputError(file, 1, "", fmt::format("column {} has no name", i + 1));
    if (!seen.insert(name).second)
      throw InputError(file, 1, raw,
                       raw == name ? "column given twice" : "label and category both given");
    const int k = PixelColumn(name);
    if (k >= 0) {
      if (!want_pixels)
        throw InputError(file, 1, raw, "pixel columns belong in the PNG strips, not the labels");
      if (l.first_pixel < 0) l.first_pixel = static_cast<int>(i);
      if (k != l.pixels || static_cast<int>(i) != l.first_pixel + k)
        throw InputError(file, 1, raw,
                         fmt::format("pixel columns must be p0..pN-1 in order, next to each other "
                                     "(expected p{} here)",
                                     l.pixels));
      ++l.pixels;
      continue;
    }
    if (!IsLabelColumn(name))
      throw InputError(file, 1, raw,
                       fmt::format("unknown column (label columns: label or {}{})",
                                   fmt::join(LabelColumns(), ", "),
                                   want_pixels ? "; pixel columns: p0..pN-1" : ""));
    l.labels.push_back(name);
    l.label_fields.push_back(static_cast<int>(i));
  }
  if (want_pixels && l.pixels != 16 && l.pixels != 32 && l.pixels != 64)
    throw InputError(
        file, 1, "",
        fmt::format("{} pixel columns: expected 16, 32 or 64 (p0..p31 for 32)", l.pixels));
  const bool has_category = seen.count("category") > 0;
  const bool has_presence = seen.count("ball_present") > 0 && seen.count("goal_present") > 0;
  if (!has_category && !has_presence)
    throw InputError(file, 1, "",
                     "no label: give a 'label' (or 'category') column, or both ball_present and "
                     "goal_present");
  return l;
}

class Field {
 public:
  Field(const std::string& file, int line, const std::string& column, const std::string& text)
      : file_(file), line_(line), column_(column), text_(text) {}
  double Double() const {
    char* end = nullptr;
    const double v = std::strtod(text_.c_str(), &end);
    if (text_.empty() || end != text_.c_str() + text_.size() || !std::isfinite(v))
      Bad("a finite number");
    return v;
  }
  int Int() const {
    int v = 0;
    const auto [p, ec] = std::from_chars(text_.data(), text_.data() + text_.size(), v);
    if (text_.empty() || ec != std::errc() || p != text_.data() + text_.size()) Bad("an integer");
    return v;
  }
  bool Bool() const {
    if (text_ == "1" || text_ == "true") return true;
    if (text_ == "0" || text_ == "false") return false;
    Bad("0 or 1");
  }
  const std::string& Text() const { return text_; }
  [[noreturn]] void Bad(const std::string& what) const {
    throw InputError(file_, line_, column_, fmt::format("expected {}, got '{}'", what, text_));
  }

 private:
  const std::string& file_;
  int line_;
  const std::string& column_;
  const std::string& text_;
};

// Sets one label of r from its column; returns false for columns checked elsewhere.
void SetLabel(vision::ImageRecord& r, const std::string& column, const Field& f) {
  vision::Scene& sc = r.scene;
  if (column == "index") {
    if (f.Int() != r.index) f.Bad(fmt::format("the row's index {}", r.index));
  } else if (column == "category") {
    if (!vision::ParseCategory(f.Text(), &r.category))
      f.Bad("a label ball, goal, ball_goal or background");
  } else if (column == "procedure") {
    if (!vision::ParseProcedure(f.Text(), &r.procedure)) f.Bad("a procedure");
  } else if (column == "config") {
    r.config = f.Int();
  } else if (column == "sweep") {
    r.sweep = f.Int();
  } else if (column == "robot_x_m") {
    sc.robot.x = f.Double();
  } else if (column == "robot_y_m") {
    sc.robot.y = f.Double();
  } else if (column == "robot_theta_rad") {
    sc.robot.theta = f.Double();
  } else if (column == "has_ball") {
    sc.has_ball = f.Bool();
  } else if (column == "ball_x_m") {
    sc.ball.x() = f.Double();
  } else if (column == "ball_y_m") {
    sc.ball.y() = f.Double();
  } else if (column == "light_level") {
    sc.light_level = f.Double();
  } else if (column == "shade") {
    if (!vision::ParseShade(f.Text(), &sc.shade)) f.Bad("a shade (none, robot, ball, goal)");
  } else if (column == "shade_factor") {
    sc.shade_factor = f.Double();
  } else if (column == "spin_dps") {
    sc.spin_dps = f.Double();
  } else if (column == "ball_present") {
    r.ball_present = f.Bool();
  } else if (column == "goal_present") {
    r.goal_present = f.Bool();
  } else if (column == "ball_position") {
    r.ball_position = f.Double();
    if (r.ball_position < 0.0 || r.ball_position > 1.0) f.Bad("a position in [0, 1]");
  } else if (column == "image_class") {
    int cls = -1;
    const std::string& t = f.Text();
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), cls);
    if (ec != std::errc() || p != t.data() + t.size()) cls = world::ImageClassFromName(t);
    if (cls < 0 || cls >= world::NumImageClasses())
      f.Bad(fmt::format("an image class 0..{} or its name", world::NumImageClasses() - 1));
    r.image_class = cls;
  } else if (column == "ball_state") {
    r.ball_state = f.Int();
  } else if (column == "goal_state") {
    r.goal_state = f.Int();
  } else if (column == "overlap") {
    r.overlap = f.Int();
  } else if (column == "ball_width_deg") {
    r.ball_width_deg = f.Double();
  } else if (column == "goal_width_deg") {
    r.goal_width_deg = f.Double();
  } else if (column == "ball_distance_m") {
    r.ball_distance_m = f.Double();
  } else if (column == "goal_distance_m") {
    r.goal_distance_m = f.Double();
  } else if (column == "ball_angle_deg") {
    r.ball_angle_deg = f.Double();
  } else if (column == "goal_angle_deg") {
    r.goal_angle_deg = f.Double();
  } else if (column == "ball_visible_fraction") {
    r.ball_visible_fraction = f.Double();
  } else {
    EVOBALL_CHECK(false, "unhandled label column " + column);
  }
}

Category CategoryOf(bool ball, bool goal) {
  if (ball && goal) return Category::kBallGoal;
  if (ball) return Category::kBall;
  if (goal) return Category::kGoal;
  return Category::kBackground;
}

// Parses the label fields of one row into a record and checks that they agree.
vision::ImageRecord ParseRecord(const std::string& file, int line, const Layout& l,
                                const std::vector<std::string>& fields, int index) {
  vision::ImageRecord r;
  r.index = index;
  r.procedure = vision::Procedure::kImported;
  bool has_category = false, has_presence = false, has_class = false;
  for (std::size_t k = 0; k < l.labels.size(); ++k) {
    const std::string& column = l.labels[k];
    SetLabel(r, column,
             Field(file, line, column, fields[static_cast<std::size_t>(l.label_fields[k])]));
    has_category = has_category || column == "category";
    has_presence = has_presence || column == "ball_present";
    has_class = has_class || column == "image_class";
  }
  if (!has_presence) {
    r.ball_present = r.category == Category::kBall || r.category == Category::kBallGoal;
    r.goal_present = r.category == Category::kGoal || r.category == Category::kBallGoal;
  }
  const Category expected = CategoryOf(r.ball_present, r.goal_present);
  if (!has_category) r.category = expected;
  if (r.category != expected)
    throw InputError(file, line, "category",
                     fmt::format("'{}' contradicts ball_present {} and goal_present {}",
                                 vision::CategoryName(r.category), r.ball_present ? 1 : 0,
                                 r.goal_present ? 1 : 0));
  if (has_class) {
    const world::ImageClassParts parts = world::ImageClassPartsOf(r.image_class);
    if ((parts.ball != world::EdgeState::kNone) != r.ball_present ||
        (parts.goal != world::EdgeState::kNone) != r.goal_present)
      throw InputError(
          file, line, "image_class",
          fmt::format("'{}' contradicts the label '{}'", world::ImageClassName(r.image_class),
                      vision::CategoryName(r.category)));
  }
  return r;
}

// Lines of a text file with their numbers (CRLF accepted, blank lines skipped).
std::vector<std::pair<int, std::string>> Lines(const std::string& text) {
  std::vector<std::pair<int, std::string>> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    out.emplace_back(n, line);
  }
  return out;
}

void CheckFieldCount(const std::string& file, int line, const Layout& l,
                     const std::vector<std::string>& f) {
  if (f.size() != l.fields)
    throw InputError(file, line, "",
                     fmt::format("ragged row: {} fields, the header has {}", f.size(), l.fields));
}

vision::ImportedImages ReadLabelled(const std::string& path, bool with_pixels,
                                    std::vector<std::pair<int, std::string>>* rows,
                                    Layout* layout) {
  const auto lines = Lines(ReadFile(path));
  if (lines.empty()) throw InputError(path, 0, "", "empty file (expected a header line)");
  if (lines.front().first != 1) throw InputError(path, 1, "", "the first line must be the header");
  *layout = ReadHeader(path, lines.front().second, with_pixels);
  rows->assign(lines.begin() + 1, lines.end());
  if (rows->empty()) throw InputError(path, 0, "", "no images (only a header)");
  vision::ImportedImages out;
  out.label_columns = layout->labels;
  out.source = path;
  out.records.reserve(rows->size());
  int index = 0;
  for (const auto& [line, text] : *rows) {
    const std::vector<std::string> f = SplitFields(text);
    CheckFieldCount(path, line, *layout, f);
    out.records.push_back(ParseRecord(path, line, *layout, f, index++));
  }
  return out;
}

}  // namespace

vision::ImportedImages ReadImportCsv(const std::string& path) {
  std::vector<std::pair<int, std::string>> rows;
  Layout l;
  vision::ImportedImages out = ReadLabelled(path, true, &rows, &l);
  out.pixels = l.pixels;
  out.bytes.reserve(rows.size() * static_cast<std::size_t>(l.pixels));
  for (const auto& [line, text] : rows) {
    const std::vector<std::string> f = SplitFields(text);
    for (int k = 0; k < l.pixels; ++k) {
      const std::string& t = f[static_cast<std::size_t>(l.first_pixel + k)];
      int v = -1;
      const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (t.empty() || ec != std::errc() || p != t.data() + t.size() || v < 0 || v > 255)
        throw InputError(path, line, fmt::format("p{}", k),
                         fmt::format("expected a grey level, an integer 0-255, got '{}'", t));
      out.bytes.push_back(static_cast<std::uint8_t>(v));
    }
  }
  return out;
}

vision::ImportedImages ReadImportPng(const std::string& labels_path,
                                     const std::vector<std::string>& png_paths) {
  if (png_paths.empty()) throw InputError("", 0, "--png", "at least one PNG file is needed");
  std::vector<std::pair<int, std::string>> rows;
  Layout l;
  vision::ImportedImages out = ReadLabelled(labels_path, false, &rows, &l);
  int width = 0;
  std::string first;
  for (const std::string& png : png_paths) {
    const std::string bytes = ReadFile(png);
    const std::vector<std::uint8_t> buf(bytes.begin(), bytes.end());
    cv::Mat m;
    try {
      m = cv::imdecode(buf, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      m = cv::Mat();
    }
    if (m.empty()) throw InputError(png, 0, "", "not a readable PNG image");
    if (m.depth() != CV_8U || m.channels() != 1)
      throw InputError(png, 0, "",
                       fmt::format("expected an 8-bit grey image, got {} channel(s) of {} bits",
                                   m.channels(), m.depth() == CV_16U ? 16 : 8));
    if (m.cols != 16 && m.cols != 32 && m.cols != 64)
      throw InputError(png, 0, "", fmt::format("width {}: expected 16, 32 or 64 pixels", m.cols));
    if (width == 0) {
      width = m.cols;
      first = png;
    } else if (m.cols != width) {
      throw InputError(
          png, 0, "",
          fmt::format("width {} does not match the {} pixels of {}", m.cols, width, first));
    }
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x) out.bytes.push_back(m.at<std::uint8_t>(y, x));
  }
  out.pixels = width;
  const std::size_t strips = out.bytes.size() / static_cast<std::size_t>(width);
  if (strips != out.records.size())
    throw InputError(
        labels_path, 0, "",
        fmt::format("{} label rows but {} strips in the PNG file(s)", out.records.size(), strips));
  out.source = fmt::format("{} with {}", labels_path, fmt::join(png_paths, ", "));
  return out;
}

std::string StripsPng(const std::vector<std::uint8_t>& bytes, int pixels) {
  EVOBALL_CHECK(
      pixels > 0 && bytes.size() % static_cast<std::size_t>(pixels) == 0 && !bytes.empty(),
      "strips must be whole rows");
  const int rows = static_cast<int>(bytes.size() / static_cast<std::size_t>(pixels));
  cv::Mat m(rows, pixels, CV_8UC1, const_cast<std::uint8_t*>(bytes.data()));
  std::vector<std::uint8_t> png;
  cv::imencode(".png", m, png);
  return std::string(png.begin(), png.end());
}

std::string ExportDatasetCsv(const vision::Dataset& d, int pixels, bool with_pixels) {
  const int res = d.ResolutionIndex(pixels);
  if (res < 0)
    throw InputError("", 0, "pixels",
                     fmt::format("the dataset has no {}-pixel images (it has {})", pixels,
                                 fmt::join(d.pixels, ", ")));
  const std::vector<std::string> labels = [&] {
    std::istringstream in(LabelsCsv(d.records));
    std::vector<std::string> v;
    std::string line;
    while (std::getline(in, line)) v.push_back(line);
    return v;
  }();
  std::string s;
  s.reserve(d.records.size() * static_cast<std::size_t>(200 + 4 * pixels));
  auto out = std::back_inserter(s);
  s += labels[0];
  if (with_pixels)
    for (int k = 0; k < pixels; ++k) fmt::format_to(out, ",p{}", k);
  s += '\n';
  for (int i = 0; i < d.size(); ++i) {
    s += labels[static_cast<std::size_t>(i) + 1];
    if (with_pixels)
      for (std::uint8_t v : d.Image(res, i)) fmt::format_to(out, ",{}", v);
    s += '\n';
  }
  return s;
}

}  // namespace evoball::io

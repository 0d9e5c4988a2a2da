#include "report/dataset_card.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>

#include "io/image_io.h"
#include "world/visibility.h"

namespace evoball::report {

std::string DatasetCardMarkdown(const vision::Dataset& d, const std::string& generator) {
  std::array<int, vision::kNumCategories> per_cat{};
  std::map<int, int> per_class;
  std::array<int, vision::kNumProcedures> per_proc{};
  int shaded = 0, spinning = 0;
  for (const auto& r : d.records) {
    ++per_cat[static_cast<std::size_t>(r.category)];
    ++per_class[r.image_class];
    ++per_proc[static_cast<std::size_t>(r.procedure)];
    shaded += r.scene.shade != vision::Shade::kNone ? 1 : 0;
    spinning += r.scene.spin_dps != 0.0 ? 1 : 0;
  }
  std::string s;
  auto out = std::back_inserter(s);
  fmt::format_to(out, "# Dataset card\n\n");
  if (!d.import_source.empty())
    fmt::format_to(out,
                   "Line images imported by `{}` from {} (seed {} draws the splits). Label "
                   "columns given: {}. {}\n\n",
                   generator, d.import_source, d.config.seed, fmt::join(d.label_columns, ", "),
                   d.HasGeometry() ? "Robot and ball poses are known: the world model's view "
                                     "labels every image."
                                   : "Robot and ball poses are not known: characterisation "
                                     "cannot bucket by geometric factors (docs/vision.md).");
  else
    fmt::format_to(out,
                   "Synthetic K213 line images rendered headless by `{}` from the generator config "
                   "in `config.yaml` (seed {}). Sampling follows section 6.4 of the thesis: sweeps "
                   "turning past the ball in {} degree steps and reversing away from it; the same "
                   "for the goal at offsets from its centre line; goal sweeps at a coarser scale "
                   "with the ball placed in front; background images. Light varies per placement "
                   "({} to {}), and objects are shaded intermittently (p = {}). Labels come from "
                   "the world model's visibility geometry (world::ComputeView).\n\n",
                   generator, d.config.seed, d.config.sampling.sweep_step_deg,
                   d.config.lighting.light_min, d.config.lighting.light_max,
                   d.config.lighting.shade_probability);
  fmt::format_to(out, "- images: {} at {} pixels\n", d.size(), fmt::join(d.pixels, ", "));
  fmt::format_to(out, "- shaded images: {}; spinning images: {}\n\n", shaded, spinning);
  fmt::format_to(out, "## Categories\n\n| category | images |\n|---|---|\n");
  for (int k = 0; k < vision::kNumCategories; ++k)
    fmt::format_to(out, "| {} | {} |\n", vision::CategoryName(static_cast<vision::Category>(k)),
                   per_cat[static_cast<std::size_t>(k)]);
  fmt::format_to(out, "\n## Procedures\n\n| procedure | images |\n|---|---|\n");
  for (int k = 0; k < vision::kNumProcedures; ++k)
    if (k < 4 || per_proc[static_cast<std::size_t>(k)] > 0)
      fmt::format_to(out, "| {} | {} |\n", vision::ProcedureName(static_cast<vision::Procedure>(k)),
                     per_proc[static_cast<std::size_t>(k)]);
  fmt::format_to(out,
                 "\n## Splits\n\n| split | images | ball | goal | ball_goal | background |\n"
                 "|---|---|---|---|---|---|\n");
  for (const auto& sp : d.splits) {
    std::array<int, vision::kNumCategories> c{};
    for (int i : sp.indices) ++c[static_cast<std::size_t>(d.records[i].category)];
    fmt::format_to(out, "| {} | {} | {} | {} | {} | {} |\n", sp.name, sp.indices.size(), c[0], c[1],
                   c[2], c[3]);
  }
  fmt::format_to(out,
                 "\nTraining-side splits (train, goal_train), validation-side splits "
                 "(validation, goal_validation) and test never share an image or pose.\n");
  fmt::format_to(out,
                 "\n## Image classes (section 6.1)\n\n| class | name | images |\n|---|---|---|\n");
  for (const auto& [cls, n] : per_class)
    fmt::format_to(out, "| {} | {} | {} |\n", cls, world::ImageClassName(cls), n);
  fmt::format_to(out, "\nClass names: world::ImageClassName; files and columns: docs/vision.md.\n");
  return s;
}

std::string ContactSheetPng(const vision::Dataset& d, vision::Category category, int max_images) {
  int best = 0;
  for (std::size_t r = 1; r < d.pixels.size(); ++r)
    if (d.pixels[r] > d.pixels[static_cast<std::size_t>(best)]) best = static_cast<int>(r);
  const int pixels = d.pixels[static_cast<std::size_t>(best)];
  std::vector<int> chosen;
  for (const auto& rec : d.records) {
    if (rec.category != category) continue;
    chosen.push_back(rec.index);
  }
  // An even spread over the category rather than the first few of one sweep.
  std::vector<int> picked;
  const int n = static_cast<int>(chosen.size());
  const int m = std::min(n, max_images);
  for (int j = 0; j < m; ++j)
    picked.push_back(
        chosen[static_cast<std::size_t>(static_cast<long long>(j) * n / std::max(m, 1))]);
  constexpr int kScale = 512;  // sheet width, pixels
  constexpr int kRow = 10;     // strip height
  constexpr int kGap = 2;
  const int rows = std::max(1, static_cast<int>(picked.size()));
  const int height = rows * (kRow + kGap);
  std::vector<std::uint8_t> sheet(static_cast<std::size_t>(height) * kScale, 128);
  for (int j = 0; j < static_cast<int>(picked.size()); ++j) {
    const auto strip = d.Image(best, picked[static_cast<std::size_t>(j)]);
    for (int x = 0; x < kScale; ++x) {
      const std::uint8_t v = strip[static_cast<std::size_t>(x * pixels / kScale)];
      for (int y = 0; y < kRow; ++y)
        sheet[static_cast<std::size_t>(j * (kRow + kGap) + y) * kScale + x] = v;
    }
  }
  return io::EncodeGreyPng(sheet, kScale, height);
}

std::vector<io::NamedFile> DatasetPresentationFiles(const vision::Dataset& d,
                                                    const std::string& generator) {
  std::vector<io::NamedFile> files;
  files.push_back({"card.md", DatasetCardMarkdown(d, generator)});
  for (int k = 0; k < vision::kNumCategories; ++k) {
    const auto c = static_cast<vision::Category>(k);
    files.push_back(
        {fmt::format("contact_{}.png", vision::CategoryName(c)), ContactSheetPng(d, c, 48)});
  }
  return files;
}

}  // namespace evoball::report

// The run's ledger plots (app/ledger_plots): one curve per term, each in its own
// colour, read back from the PNG's pixels.
#include "png_pixels.hpp"

#include "app/ledger_plots.hpp"
#include "ledger/ledger.hpp"
#include "render/colours.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dsph;
using dsph::render::series_colour;
using dsph::render::testing::columns_with;
using dsph::render::testing::read_png;
using dsph::render::testing::ScratchFolder;

namespace {

// A ledger whose every column is a distinct smooth curve over tU/D in [0, 10], spread
// apart so that no curve hides another.
app::LedgerHistory synthetic_ledger() {
  app::LedgerHistory ledger;
  ledger.columns = ledger_columns({"cylinder", "walls"});
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.05 * k;
    std::vector<double> row;
    for (std::size_t c = 0; c < ledger.columns.size(); ++c)
      row.push_back(c == 0 ? t : 2.0 * static_cast<double>(c % 12) + std::sin(t + c));
    ledger.rows.push_back(row);
  }
  return ledger;
}

} // namespace

TEST_CASE("ledger plots: powers.png has its nine terms and energy.png its five, one colour each",
          "[render][ledger]") {
  ScratchFolder folder;
  Case c;
  c.name = "synthetic";
  c.render.width = 1200;
  c.render.height = 400;
  app::draw_ledger_plots(c, synthetic_ledger(), folder.file(""));
  for (const auto& [file, terms] : {std::pair<const char*, std::size_t>{"powers.png", 9},
                                    std::pair<const char*, std::size_t>{"energy.png", 5}}) {
    INFO(file);
    const auto image = read_png(folder.file(file));
    CHECK(image.width == 1200);
    for (std::size_t s = 0; s < terms; ++s) {
      INFO("term " << s);
      // Each curve runs across most of the plot; a legend sample alone spans a few
      // dozen columns.
      CHECK(columns_with(image, series_colour(s), 8) > 600);
    }
    // No curve beyond the terms: the next colour appears at most in nothing.
    if (terms < render::colours::series.size())
      CHECK(columns_with(image, series_colour(terms), 8) < 5);
  }
}

TEST_CASE("ledger plots: nothing is drawn when rendering is off or there is one row",
          "[render][ledger]") {
  ScratchFolder folder;
  Case c;
  c.render.enabled = false;
  app::draw_ledger_plots(c, synthetic_ledger(), folder.file(""));
  app::LedgerHistory one = synthetic_ledger();
  one.rows.resize(1);
  c.render.enabled = true;
  app::draw_ledger_plots(c, one, folder.file(""));
  CHECK_FALSE(std::filesystem::exists(folder.file("powers.png")));
}

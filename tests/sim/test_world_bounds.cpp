// Bad world files are named and bounded: YAML shapes yaml-cpp cannot convert, files too large to
// read, `extends` cycles and over-long values, each with the file and line at fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "sim_support.hpp"

using namespace airet::sim;
using namespace airet::sim::testing;

namespace {

namespace fs = std::filesystem;

std::string rejection(const std::string& text, int* line = nullptr) {
  try {
    parse_world(text, "tiny.yaml");
  } catch (const WorldError& e) {
    if (line != nullptr) *line = e.line();
    return e.what();
  }
  return "";
}

// A scratch folder for files that `extends` one another.
struct Folder {
  fs::path dir = fs::temp_directory_path() / ("airet-world-bounds-" + std::to_string(::getpid()));
  Folder() { fs::create_directories(dir); }
  ~Folder() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

std::string load_error(const fs::path& file) {
  try {
    load_world(file);
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(WorldBounds, AComplexKeyIsNamedWithItsLine) {
  int line = 0;
  const auto e = rejection(tiny_with("? [a, b]\n: 1\n"), &line);
  EXPECT_NE(e.find("must be a single word"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("tiny.yaml:", 0), 0u) << e;
  const std::string base = tiny_world;
  EXPECT_EQ(line, 1 + std::count(base.begin(), base.end(), '\n'));
  const auto inner = rejection(replace_in(tiny_world, "rules: {", "rules: {[x]: 1, "));
  EXPECT_NE(inner.find("a key in rules must be a single word"), std::string::npos) << inner;
}

TEST(WorldBounds, AListWhereAValueBelongsIsNamedWithItsLine) {
  int line = 0;
  const std::string t = replace_in(tiny_world, "speed: 0.5", "speed: [0.5, 1]");
  const auto e = rejection(t, &line);
  EXPECT_NE(e.find("'speed' must be a single value"), std::string::npos) << e;
  EXPECT_EQ(line, 1 + static_cast<int>(std::count(
                          t.begin(), t.begin() + static_cast<long>(t.find("speed: [")), '\n')));
}

TEST(WorldBounds, AnOverLongValueIsQuotedShortened) {
  const std::string huge(1 << 20, 'x');
  const auto e = rejection(replace_in(tiny_world, "type: shelf", "type: " + huge));
  EXPECT_NE(e.find("expected one of"), std::string::npos) << e.substr(0, 300);
  EXPECT_LT(e.size(), 400u);
  EXPECT_NE(e.find("(1048576 bytes)"), std::string::npos) << e;
  const auto name =
      rejection(replace_in(tiny_world, "name: Wide", "name: " + std::string(10000, 'n')));
  EXPECT_NE(name.find("longer than 256 characters"), std::string::npos) << name.substr(0, 300);
  EXPECT_LT(name.size(), 400u);
}

TEST(WorldBounds, AWorldTooLargeIsRefusedBeforeReading) {
  const Folder f;
  const auto big = f.dir / "big.yaml";
  {
    std::ofstream out(big);
    out << tiny_world << "# ";
    out << std::string((std::size_t{5} << 20), 'x') << '\n';
  }
  const auto e = load_error(big);
  EXPECT_NE(e.find("larger than a world file may be (4 MiB)"), std::string::npos) << e;
  EXPECT_EQ(e.rfind(big.string() + ": ", 0), 0u) << e;
  const auto zero = load_error("/dev/zero");  // endless: cut after the limit
  EXPECT_NE(zero.find("larger than a world file may be"), std::string::npos) << zero;
}

TEST(WorldBounds, AWorldExtendingItselfIsANamedCycle) {
  const Folder f;
  const auto self = f.write("self.yaml", "airet_world: 1\nextends: self.yaml\n");
  auto e = load_error(self);
  EXPECT_NE(e.find(":2: 'extends' cycle: self.yaml → self.yaml"), std::string::npos) << e;
  f.write("a.yaml", "airet_world: 1\nextends: b.yaml\n");
  f.write("b.yaml", "airet_world: 1\nextends: c.yaml\n");
  f.write("c.yaml", "airet_world: 1\nextends: ./a.yaml\n");
  e = load_error(f.dir / "a.yaml");
  EXPECT_NE(e.find("'extends' cycle: a.yaml → b.yaml → c.yaml → a.yaml"), std::string::npos) << e;
  EXPECT_EQ(e.rfind((f.dir / "c.yaml").string() + ":2: ", 0), 0u) << e;
}

TEST(WorldBounds, DuplicateTopLevelKeysAreRefused) {
  const auto e = rejection(tiny_with("seed: 9\n"));
  EXPECT_NE(e.find("duplicate key 'seed' in world file"), std::string::npos) << e;
}

// Issue #17: `extends` can add, replace or remove single items of the named lists.
TEST(WorldExtends, MergeAddsAndReplacesItemsByNameAndRemoveDropsThem) {
  const Folder f;
  f.write("base.yaml", tiny_world);
  const auto variant = f.write("variant.yaml", R"(airet_world: 1
extends: base.yaml
places:
  merge:
    - {name: Crate, type: other, position: [2, 2], slots: [{name: C1, width: 0.3, height: 0.4, depth: 0.4}]}
products:
  merge:
    - {name: Small, shape: box, width: 0.10, depth: 0.06, height: 0.15, mass: 0.9, material: cardboard, slot: C1}
    - {name: Extra, shape: box, width: 0.10, depth: 0.06, height: 0.15, mass: 0.2, material: cardboard, slot: S2}
  remove: [Top]
faults:
  merge:
    - {component: ServoMotor, at_use: 2}
)");
  const World w = load_world(variant);
  ASSERT_EQ(w.places.size(), 3u);
  EXPECT_EQ(w.places[2].name, "Crate");
  ASSERT_EQ(w.products.size(), 4u);  // Wide, Small (replaced, in place), Bottle, Extra
  EXPECT_EQ(w.products[1].name, "Small");
  EXPECT_DOUBLE_EQ(w.products[1].mass, 0.9);
  EXPECT_EQ(w.slots[w.products[1].slot].name, "C1");
  EXPECT_EQ(w.products[3].name, "Extra");
  EXPECT_EQ(w.product_index("Top"), no_index);
  ASSERT_EQ(w.faults.size(), 1u);
  EXPECT_EQ(w.components[w.faults[0].component].name, "ServoMotor");
  EXPECT_EQ(w.robots.size(), 1u);  // untouched sections come from the base
}

TEST(WorldExtends, AListStillReplacesTheSectionWhole) {
  const Folder f;
  f.write("base.yaml", tiny_world);
  const auto variant = f.write("variant.yaml",
                               "airet_world: 1\nextends: base.yaml\nproducts:\n"
                               "  - {name: Only, shape: box, width: 0.1, depth: 0.06, height: "
                               "0.15, mass: 0.2, material: cardboard, slot: S1}\n");
  const World w = load_world(variant);
  ASSERT_EQ(w.products.size(), 1u);
  EXPECT_EQ(w.products[0].name, "Only");
}

TEST(WorldExtends, RemovingWhatTheBaseLacksIsNamed) {
  const Folder f;
  f.write("base.yaml", tiny_world);
  const auto variant =
      f.write("variant.yaml", "airet_world: 1\nextends: base.yaml\nproducts:\n  remove: [Ghost]\n");
  const auto e = load_error(variant);
  EXPECT_NE(e.find("variant.yaml:4: 'products': cannot remove 'Ghost'"), std::string::npos) << e;
  const auto typo =
      f.write("typo.yaml", "airet_world: 1\nextends: base.yaml\nproducts:\n  marge: []\n");
  EXPECT_NE(load_error(typo).find("unknown key 'marge'"), std::string::npos) << load_error(typo);
}

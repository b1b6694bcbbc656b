// Hostile input (issue 13): every reproducer of the reader's crashes, hangs and broken messages, and the
// fuzzers' regression inputs (tests/data/fuzz/), must give an InputError whose message is one line,
// "FILE:LINE:COL: error: ...", with a non-empty message: never a crash, a hang or a raw control byte.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "input_error_of.hpp"
#include "output_files.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/core/text.hpp"
#include "rotorsim/io/airfoil_files.hpp"
#include "rotorsim/io/case_reader.hpp"
#include "rotorsim/io/csv_table.hpp"
#include "scratch_dir.hpp"

#ifndef ROTORSIM_SOURCE_DIR
#error "ROTORSIM_SOURCE_DIR must name the project's source directory"
#endif
#ifndef ROTORSIM_TEST_OUTPUT_DIR
#define ROTORSIM_TEST_OUTPUT_DIR "."
#endif

namespace fs = std::filesystem;
using namespace rotorsim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const fs::path kSource = ROTORSIM_SOURCE_DIR;

struct Scratch : rotorsim::test::ScratchDir {
  Scratch() : ScratchDir("hostile_input") {}
};

using rotorsim::test::errorOf;

using rotorsim::test::slurp;

/// The error contract: one line of printable text, "FILE:LINE:COL: error: " then a non-empty message.
void checkShape(const InputError& e, const std::string& file) {
  const std::string w = e.what();
  INFO(escapeText(w));
  CHECK(w.find('\n') == std::string::npos);
  CHECK(w.find('\r') == std::string::npos);
  for (const char c : w) CHECK(!(static_cast<unsigned char>(c) < 0x20 || c == 0x7f));
  CHECK_THAT(
      w, StartsWith(file + ":" + std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": error: "));
  CHECK(e.line() >= 1);
  CHECK(e.column() >= 1);
  CHECK(!e.message().empty());
}

const std::string kBase =
    "schema_version: 1\n"
    "analysis: {type: static}\n"
    "rotor:\n"
    "  omega_rad_s: 10.0\n"
    "  blade:\n"
    "    length_m: 1.0\n"
    "    elements: 4\n"
    "    sections:\n"
    "      - r_m: 0.0\n"
    "        stiffness_diag: [1.0e6, 1.0e20, 1.0e20, 50.0, 50.0, 1000.0]\n"
    "        mass_per_length_kg_m: 0.2\n"
    "        inertia_diag: [1.0e-4, 1.0e-6, 1.0e-4]\n";

// The ten-line alias bomb: l9 would expand to 9^10 (3.5e9) scalars.
std::string aliasBomb() {
  std::string s = "schema_version: 1\nl0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i <= 9; ++i) {
    s += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) s += (k ? ", *l" : "*l") + std::to_string(i - 1);
    s += "]\n";
  }
  return s;
}

}  // namespace

TEST_CASE("hostile input: escapeText keeps messages on one line", "[unit]") {
  CHECK(escapeText("a\nb") == "a\\nb");
  CHECK(escapeText("a\r\tb") == "a\\r\\tb");
  CHECK(escapeText("\x1b[31mred") == "\\x1b[31mred");
  CHECK(escapeText(std::string("x\0y", 3)) == "x\\x00y");
  CHECK(escapeText("del\x7f") == "del\\x7f");
  CHECK(escapeText("caf\xc3\xa9 \xe2\x80\x94") == "caf\xc3\xa9 \xe2\x80\x94");  // valid UTF-8 is kept
  CHECK(escapeText("\xff\xc3") == "\\xff\\xc3");                                // invalid UTF-8 is not
  CHECK(escapeText("\xc2\x9b"
                   "2J") == "\\u009b2J");  // a C1 control (CSI)
  CHECK(escapeText(std::string(100, 'x'), 60) == std::string(60, 'x') + "\xe2\x80\xa6");
  CHECK(escapeText(std::string(60, 'x'), 60) == std::string(60, 'x'));
  const std::string once = escapeText("a\nb\x1b\xff");
  CHECK(escapeText(once) == once);  // InputError::format may escape escaped text again
}

TEST_CASE("hostile input: InputError::format guarantees a single line", "[unit]") {
  const InputError e("dir\n/x\x1b.yaml", 3, 4, "key\rpath", "bad\nvalue", "one\ttwo");
  CHECK(std::string(e.what()) ==
        "dir\\n/x\\x1b.yaml:3:4: error: key\\rpath: bad\\nvalue (expected one\\ttwo)");
  const InputError empty("f.csv", 1, 1, "", "");
  CHECK(std::string(empty.what()) == "f.csv:1:1: error: invalid input");
}

TEST_CASE("hostile input: alias cycles, alias bombs and deep nesting are refused", "[unit]") {
  SECTION("a self-referencing alias in the file") {
    const InputError e = errorOf([] { readCaseText("name: &S [*S]\n", "a.yaml"); });
    checkShape(e, "a.yaml");
    CHECK(e.line() == 1);
    CHECK_THAT(e.message(), Contains("recursive alias"));
  }
  SECTION("a self-referencing mapping alias") {
    const InputError e = errorOf([] { readCaseText("a: &A {b: *A}\n", "a.yaml"); });
    checkShape(e, "a.yaml");
    CHECK_THAT(e.message(), Contains("recursive alias"));
  }
  SECTION("a self-referencing alias through --set") {
    const InputError e = errorOf([] { readCaseText(kBase, "a.yaml", {"name=&S [*S]"}); });
    CHECK(e.file() == "--set");
    CHECK_THAT(e.message(), Contains("recursive alias"));
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
  SECTION("the ten-line alias bomb, refused before it is expanded") {
    // was: no answer in 60 s, 24 GB. The expanded size is counted on the alias graph (memoised), so the
    // refusal points at the innermost list past the budget, l5 (9^6 = 531441 scalars), not at a node deep
    // inside a partial expansion.
    const InputError e = errorOf([] { readCaseText(aliasBomb(), "bomb.yaml"); });
    checkShape(e, "bomb.yaml");
    CHECK_THAT(e.message(), Contains("expands to more than 200000 nodes"));
    CHECK(e.line() == 7);
    CHECK(e.column() == 5);  // yaml-cpp marks an anchored node at its anchor
  }
  SECTION("the alias bomb through --set") {
    std::string v = "{a: &a [x, x, x, x, x, x, x, x], ";
    for (int i = 1; i < 8; ++i) {
      v += "b" + std::to_string(i) + ": &b" + std::to_string(i) + " [";
      for (int k = 0; k < 8; ++k)
        v += std::string(k ? ", " : "") + (i == 1 ? "*a" : "*b" + std::to_string(i - 1));
      v += "], ";
    }
    v += "z: 1}";
    const InputError e = errorOf([&] { readCaseText(kBase, "a.yaml", {"rotor.extra=" + v}); });
    CHECK(e.file() == "--set");
    CHECK_THAT(e.message(), Contains("expands to more than"));
  }
  SECTION("deep flow nesting is stopped on the text, before yaml-cpp recurses") {
    for (const char* open : {"[", "{a: "}) {
      std::string s = "x: ";
      for (int i = 0; i < 100000; ++i) s += open;
      const InputError e = errorOf([&] { readCaseText(s, "deep.yaml"); });
      checkShape(e, "deep.yaml");
      CHECK(e.line() == 1);
      CHECK_THAT(e.message(), Contains("nesting deeper than 64 levels"));
    }
  }
  SECTION("deep block nesting, compact and indented") {
    std::string compact = "x:\n";
    for (int i = 0; i < 50000; ++i) compact += "- ";
    compact += "1\n";
    const InputError e = errorOf([&] { readCaseText(compact, "deep.yaml"); });
    checkShape(e, "deep.yaml");
    CHECK(e.line() == 2);
    CHECK_THAT(e.message(), Contains("nesting deeper"));
    std::string indented;
    for (int i = 0; i < 100; ++i) indented += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
    const InputError f = errorOf([&] { readCaseText(indented, "deep.yaml"); });
    checkShape(f, "deep.yaml");
    CHECK(f.line() == 65);
    CHECK_THAT(f.message(), Contains("nesting deeper"));
  }
  SECTION("deep nesting through --set") {
    const InputError e = errorOf([] { readCaseText(kBase, "a.yaml", {"name=" + std::string(5000, '[')}); });
    CHECK(e.file() == "--set");
    CHECK_THAT(e.message(), Contains("nesting deeper"));
  }
  SECTION("nesting within the limit is read") {
    std::string v = "rotor.extra=";
    for (int i = 0; i < 20; ++i) v += "[";
    for (int i = 0; i < 20; ++i) v += "]";
    const InputError e = errorOf([&] { readCaseText(kBase, "a.yaml", {v}); });
    CHECK_THAT(e.message(), Contains("unknown key 'extra'"));  // got past the reader's limits
  }
}

TEST_CASE("hostile input: file size, empty files, line ends and binary bytes", "[unit]") {
  Scratch s;
  SECTION("a case file over the size limit") {
    const std::string path = s.write("big.yaml", kBase + "# " + std::string(5u << 20, 'x') + "\n");
    const InputError e = errorOf([&] { readCase(path); });
    checkShape(e, path);
    CHECK_THAT(e.message(), Contains("larger than the limit of 4194304 bytes"));
  }
  SECTION("an empty file, and one of only comments, are 1:1") {
    for (const std::string text : {"", "\n\n", "# nothing\n"}) {
      const InputError e = errorOf([&] { readCaseText(text, "e.yaml"); });
      checkShape(e, "e.yaml");
      CHECK(e.line() == 1);
      CHECK_THAT(e.message(), Contains("the case file is empty"));
    }
  }
  SECTION("CR-only, CRLF and a byte-order mark read as the LF case") {
    const CaseSpec lf = readCaseText(kBase, "lf.yaml");
    std::string cr = kBase, crlf;
    for (char& c : cr)
      if (c == '\n') c = '\r';
    for (const char c : kBase) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    for (const std::string& text : {cr, crlf, "\xEF\xBB\xBF" + kBase}) {
      const CaseSpec c = readCaseText(text, "x.yaml");
      CHECK(c.rotor.blade.elements == lf.rotor.blade.elements);
      CHECK(c.rotor.blade.length_m == lf.rotor.blade.length_m);
      CHECK(c.rotor.blade.sections.size() == 1);
    }
    // And the line numbers of an error are the same as with LF.
    std::string bad = kBase;
    bad.replace(bad.find("elements: 4"), 11, "elements: x");
    for (char& c : bad)
      if (c == '\n') c = '\r';
    const InputError e = errorOf([&] { readCaseText(bad, "cr.yaml"); });
    CHECK(e.line() == 7);
    CHECK(e.key() == "rotor.blade.elements");
  }
  SECTION("NUL and other control bytes in a case file") {
    const InputError e =
        errorOf([&] { readCaseText(kBase + "name: a\0b\n" + std::string(1, '\0'), "n.yaml"); });
    checkShape(e, "n.yaml");
    const InputError f = errorOf([&] {
      readCaseText(
          "schema_version: 1\nname: a\x01"
          "b\n",
          "n.yaml");
    });
    checkShape(f, "n.yaml");
    CHECK(f.line() == 2);
    CHECK(f.column() == 8);
    CHECK_THAT(f.message(), Contains("binary content: control byte \\x01"));
  }
  SECTION("a table of two NUL bytes") {
    const std::string path = s.write("af.csv", std::string(2, '\0'));
    const InputError e = errorOf([&] { readCsvPolar(path); });
    checkShape(e, path);
    CHECK(e.line() == 1);
    CHECK(e.column() == 1);
    CHECK_THAT(e.message(), Contains("binary content") && Contains("(NUL)"));
    const InputError f = errorOf([&] { readC81(path); });
    checkShape(f, path);
    CHECK_THAT(f.message(), Contains("binary content"));
  }
  SECTION("a table with no header row, and an empty table") {
    const std::string path = s.write("h.csv", "# only a comment\n\n");
    const InputError e = errorOf([&] { readCsvTable(path); });
    checkShape(e, path);
    CHECK_THAT(e.message(), Contains("no header row"));
    const std::string empty = s.write("e.csv", "");
    checkShape(errorOf([&] { readCsvTable(empty); }), empty);
    const std::string c81 = s.write("e.c81", "");
    const InputError g = errorOf([&] { readC81(c81); });
    checkShape(g, c81);
    CHECK_THAT(g.message(), Contains("the C81 file is empty"));
  }
  SECTION("a CSV table with CR line ends reads as with LF") {
    const std::string path = s.write("cr.csv", "alpha_deg,cl,cd,cm\r-10,-1,0.01,0\r10,1,0.01,0\r");
    const CsvTable t = readCsvTable(path);
    CHECK(t.rows.size() == 2);
    CHECK(t.row_lines[1] == 3);
  }
}

TEST_CASE("hostile input: offending text is quoted with escapes, never raw", "[unit]") {
  SECTION("a newline in a value") {
    std::string text = kBase;
    text.replace(text.find("elements: 4"), 11, "elements: \"a\\nb\"");
    const InputError e = errorOf([&] { readCaseText(text, "q.yaml"); });
    checkShape(e, "q.yaml");
    CHECK_THAT(e.message(), Contains("\"a\\nb\""));
  }
  SECTION("ANSI escapes in a value and in a key") {
    std::string text = kBase;
    text.replace(text.find("elements: 4"), 11, "elements: \"\\e[2J\\e[31mred\"");
    const InputError e = errorOf([&] { readCaseText(text, "q.yaml"); });
    checkShape(e, "q.yaml");
    CHECK_THAT(e.message(), Contains("\\x1b[2J"));
    const InputError k = errorOf([&] { readCaseText(kBase + "\"\\e[31mkey\": 1\n", "q.yaml"); });
    checkShape(k, "q.yaml");
    CHECK_THAT(k.message(), Contains("unknown key '\\x1b[31mkey'"));
  }
  SECTION("long text is cut") {
    std::string text = kBase;
    text.replace(text.find("elements: 4"), 11, "elements: " + std::string(500, 'z'));
    const InputError e = errorOf([&] { readCaseText(text, "q.yaml"); });
    checkShape(e, "q.yaml");
    CHECK(e.message().size() < 200);
    CHECK_THAT(e.message(), Contains("\xe2\x80\xa6"));
  }
  SECTION("escapes through --set") {
    const InputError e = errorOf([] { readCaseText(kBase, "q.yaml", {"rotor.blade.elements=\"a\\nb\""}); });
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
    CHECK_THAT(e.message(), Contains("a\\nb"));
  }
}

TEST_CASE("hostile input: an error in a table file names the table's line and the case key", "[unit]") {
  Scratch s;
  s.write("af.csv", "alpha_deg,cl,cd,cm\n-10,-1,0.01,0\n10,one,0.01,0\n");
  const std::string text = kBase + "  aero:\n    chord_m: 0.05\n    airfoil: {csv: af.csv}\n";
  const std::string path = s.write("c.yaml", text);
  const InputError e = errorOf([&] { readCase(path); });
  checkShape(e, (s.dir / "af.csv").string());
  CHECK(e.line() == 3);
  CHECK(e.column() == 4);
  CHECK(e.key() == "rotor.aero.airfoil.csv");
  CHECK_THAT(e.message(),
             Contains("cl: not a number: 'one'") && Contains("(in the table named at " + path + ":15:"));
  s.write("nul.c81", std::string(2, '\0'));
  const std::string c81 =
      s.write("d.yaml", kBase + "  aero:\n    chord_m: 0.05\n    airfoil: {c81: nul.c81}\n");
  const InputError f = errorOf([&] { readCase(c81); });
  checkShape(f, (s.dir / "nul.c81").string());
  CHECK(f.key() == "rotor.aero.airfoil.c81");
  CHECK_THAT(f.message(), Contains("binary content") && Contains(c81 + ":15:"));
}

TEST_CASE("hostile input: check-time consistency and limits", "[unit]") {
  const std::string hover = (kSource / "cases" / "seed_rotor_hover_uniform_2deg.yaml").string();
  const std::string ff = (kSource / "cases" / "seed_rotor_forward_flight_peters_he.yaml").string();
  SECTION("a root cutout at or beyond the tip") {
    for (const char* v : {"1.129", "5.0"}) {
      const InputError e = errorOf([&] { readCase(hover, {std::string("rotor.aero.root_cutout_m=") + v}); });
      CHECK(e.key() == "rotor.aero.root_cutout_m");
      CHECK_THAT(e.message(), Contains("at or beyond the tip (1.129 m)"));
      CHECK(e.expected() == "root_cutout_m in [0, 1.129) (before the tip, from the rotation axis)");
    }
    CHECK_NOTHROW(readCase(hover, {"rotor.aero.root_cutout_m=1.0"}));
  }
  SECTION("a chord or airfoil station off the blade") {
    const InputError e = errorOf([&] {
      readCase(hover, {"rotor.aero.chord_m=[{r_m: 0.2, chord_m: 0.06}, {r_m: 2.0, chord_m: 0.06}]"});
    });
    CHECK(e.key() == "rotor.aero.chord_m[1].r_m");
    CHECK_THAT(e.message(), Contains("off the blade"));
  }
  SECTION("inflow harmonics of 2^32, and other counts past their limits") {
    const InputError e = errorOf([&] { readCase(ff, {"rotor.inflow.harmonics=4294967296"}); });
    CHECK(e.key() == "rotor.inflow.harmonics");
    CHECK(e.expected() == "an integer in [1, 32]");
    CHECK_NOTHROW(readCase(ff, {"rotor.inflow.harmonics=32", "rotor.inflow.radial_shapes=32"}));
    CHECK(errorOf([&] { readCase(ff, {"rotor.inflow.radial_shapes=33"}); }).key() ==
          "rotor.inflow.radial_shapes");
    CHECK(errorOf([&] { readCase(hover, {"rotor.blade.elements=1001"}); }).expected() ==
          "an integer in [1, 1000]");
    CHECK(errorOf([&] { readCase(hover, {"rotor.blades=65"}); }).key() == "rotor.blades");
    CHECK(errorOf([&] { readCase(hover, {"analysis.steps_per_rev=100001"}); }).key() ==
          "analysis.steps_per_rev");
    const InputError r = errorOf([&] { readCase(hover, {"analysis.revolutions=20000"}); });
    CHECK(r.key() == "analysis.revolutions");
    CHECK_THAT(r.expected(), Contains("at most 10000 revolutions"));
  }
  SECTION("the memory estimate refuses a case above the budget, before anything is allocated") {
    std::string text = kBase;
    text.replace(text.find("elements: 4"), 11, "elements: 1000\n    order: 4");
    text.replace(text.find("{type: static}"), 14, "{type: modes, modes: {solver: dense}}");
    const InputError e = errorOf([&] { readCaseText(text, "m.yaml"); });
    checkShape(e, "m.yaml");
    CHECK(e.line() == 7);
    CHECK(e.key() == "rotor.blade.elements");
    // 4001 points of 18 unknowns, 12 at the root and tip, the pitch link, the swashplate and one inflow
    // state: 72035 unknowns, and the dense solver's n^2 matrices (about 290 GB).
    CHECK_THAT(e.message(), Contains("estimated") && Contains("GiB") && Contains("72035 unknowns"));
    text.replace(text.find("dense"), 5, "sparse");
    CHECK_NOTHROW(readCaseText(text, "m.yaml"));
  }
  SECTION("every seed case is within the limits") {
    for (const auto& f : fs::directory_iterator(kSource / "cases"))
      if (f.path().extension() == ".yaml") CHECK_NOTHROW(readCase(f.path().string()));
  }
}

TEST_CASE("hostile input: the fuzzers' regression inputs replay through the normal readers", "[unit]") {
  const fs::path dir = kSource / "tests" / "data" / "fuzz";
  const std::string seed = slurp(kSource / "cases" / "seed_rotating_beam.yaml");
  int replayed = 0;
  for (const std::string kind : {"case", "set", "c81", "csv"}) {
    if (!fs::exists(dir / kind)) continue;
    for (const auto& f : fs::directory_iterator(dir / kind)) {
      if (!f.is_regular_file() || f.path().filename() == "README.md") continue;
      INFO(f.path().string());
      ++replayed;
      try {
        if (kind == "case") readCaseText(slurp(f.path()), f.path().string());
        if (kind == "set") readCaseText(seed, "seed.yaml", {slurp(f.path())});
        if (kind == "c81") readC81(f.path().string());
        if (kind == "csv") {
          readCsvTable(f.path().string());
          readCsvPolar(f.path().string());
        }
      } catch (const InputError& e) {
        const std::string w = e.what();
        CHECK(w.find('\n') == std::string::npos);
        CHECK(!e.message().empty());
        if (e.file() != "--set") CHECK(e.line() >= 1);
      }
    }
  }
  CHECK(replayed > 0);
}

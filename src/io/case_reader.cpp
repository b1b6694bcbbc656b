// The case reader (docs/case-format.md documents every key): YAML text -> a plain tree with source positions
// (yaml_tree.hpp) -> --set overrides -> validation and resolution of each section into CaseSpec (SI), by the
// readers of case_reader_detail.hpp. Every problem is an InputError with file, 1-based line:column, the key
// path and what was expected.
#include "rotorsim/io/case_reader.hpp"

#include <fstream>

#include "case_reader_detail.hpp"
#include "rotorsim/core/text.hpp"

namespace rotorsim::case_reader_detail {

CaseSpec Reader::resolve(const Tree& root) {
  CaseSpec c;
  c.file = file_;
  if (root.kind == Tree::Kind::Null)
    fail(Pos{1, 1, false}, "", "the case file is empty", "a mapping with schema_version, analysis and rotor");
  const MapView top =
      map(root, "", {"schema_version", "name", "analysis", "rotor", "loads", "output", "flight", "trim"});
  const Tree& sv = top.need("schema_version", "schema_version: 1");
  c.schema_version = static_cast<int>(integer(sv, "schema_version"));
  if (c.schema_version != 1)
    fail(sv, "schema_version",
         "schema_version " + escapeText(sv.text, 60) + " is not supported by this version", "1");

  if (const Tree* n = top.get("name")) {
    c.name = trim(string(*n, "name", "a non-empty name without '/'"));
    const bool control = std::any_of(c.name.begin(), c.name.end(), [](char ch) {
      return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f;
    });
    if (c.name.empty() || control || c.name.find_first_of("/\\") != std::string::npos || c.name == "." ||
        c.name == "..")
      fail(*n, "name", "not a usable name: " + quoteText(n->text) + " (it is also the default output folder)",
           "a non-empty name without '/', '\\' or control characters");
  } else {
    c.name = fs::path(file_).stem().string();
  }

  readRotor(top, c);
  readAnalysis(top, c);
  readFlight(top, c);

  readTrim(top, c);

  BeamRange beam;
  beam.r0 = c.rotor.blade.root_radius_m;
  beam.r1 = c.rotor.blade.root_radius_m + c.rotor.blade.length_m;
  beam.tol = kPositionTol * std::max(1.0, beam.r1);
  if (const Tree* n = top.get("loads")) readLoads(*n, "loads", beam, c);
  readOutput(top, beam, c);
  resolveIntegrator(c.analysis, c.rotor.aero.enabled);
  checkLimits(root, c);
  return c;
}

}  // namespace rotorsim::case_reader_detail

namespace rotorsim {
namespace {

using namespace case_reader_detail;

CaseSpec readParsed(Reader& reader, const std::string& file, const std::string& text,
                    const std::vector<std::string>& overrides) {
  Tree root = parseYaml(text, file);
  for (const auto& o : overrides) applyOverride(root, o);
  return reader.resolve(root);
}

fs::path baseDir(const std::string& file) { return fs::path(file).parent_path(); }

}  // namespace

// ------------------------------------------------------------------------------------------- public API --

CaseSpec readCase(const std::string& path, const std::vector<std::string>& set_overrides) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(path, 0, 0, "", "cannot open the case file: no such file", "an existing YAML case file");
  if (fs::is_directory(path, ec))
    throw InputError(path, 0, 0, "", "cannot open the case file: it is a directory", "a YAML case file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path, 0, 0, "", "cannot open the case file for reading", "a readable YAML case file");
  // At most one chunk past the limit is read: parseYaml refuses it, and a huge file is never loaded.
  std::string text;
  readAtMost(in, text, kMaxCaseBytes);
  Reader reader(path, baseDir(path));
  return readParsed(reader, path, text, set_overrides);
}

CaseSpec readCaseText(const std::string& yaml_text, const std::string& file,
                      const std::vector<std::string>& set_overrides) {
  Reader reader(file, baseDir(file));
  return readParsed(reader, file, yaml_text, set_overrides);
}

}  // namespace rotorsim

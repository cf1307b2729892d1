// Parameter files: registry consistency, parsing, typed getters, every error kind, docs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "psph/core/error.hpp"
#include "psph/core/units.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/hydro/injection_shape.hpp"
#include "psph/io/snapshot_format.hpp"
#include "psph/kernels/kernel.hpp"
#include "psph/params/cross_checks.hpp"
#include "psph/params/docs.hpp"
#include "psph/params/edit_distance.hpp"
#include "psph/params/parse_value.hpp"
#include "psph/params/reader.hpp"
#include "psph/params/registry.hpp"

namespace psph::params {
namespace {

const std::string kRequired = "InitCondFile ic.hdf5\nOutputDir out\nTimeMax 1\n";

ParamSet parse(const std::string& text) { return parse_params(text, "run.param"); }

// The InputError message of parsing text as "run.param" (fails the test if nothing is thrown).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

// The message starts with "<where>: <key>: ", contains detail and is one line.
void expect_message(const std::string& message, const std::string& where, const std::string& key,
                    const std::string& detail) {
  EXPECT_EQ(message.rfind(where + ": " + key + ": ", 0), 0u) << message;
  EXPECT_NE(message.find(detail), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---------------------------------------------------------------- registry
TEST(Registry, NamesAreUniqueWordsAndDocsAreOneLine) {
  std::set<std::string> names;
  for (const Spec& s : registry()) {
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate " << s.name;
    EXPECT_EQ(split_words(s.name).size(), 1u) << s.name;
    EXPECT_EQ(s.name.find('%'), std::string::npos) << s.name;
    EXPECT_FALSE(s.doc.empty()) << s.name;
    for (const std::string& text : {s.doc, s.unit, s.presence.text}) {
      EXPECT_EQ(text.find('\n'), std::string::npos) << s.name;
      EXPECT_EQ(text.find('|'), std::string::npos) << s.name << " (breaks the markdown table)";
    }
    EXPECT_EQ(s.type == Type::choice, !s.choices.empty()) << s.name;
    EXPECT_EQ(find_spec(s.name), &s);
  }
}

TEST(Registry, EveryDefaultParsesAndIsInRange) {
  // default_of() runs the same checks as a value read from a file (range, choices, type).
  for (const Spec& s : registry()) {
    if (s.presence.kind == Presence::Kind::defaulted) {
      EXPECT_NO_THROW(default_of(s)) << s.name;
    }
  }
}

TEST(Registry, KernelChoicesAreTheKernelModulesNames) {
  EXPECT_EQ(find_spec("KernelType")->choices, kernel_names());
}

// Every name of an enum's table is a valid value of its key and reads back as that enum value.
template <class E, std::size_t N>
void expect_choice_key_reads(const std::string& key, const ChoiceTable<E, N>& table) {
  EXPECT_EQ(find_spec(key)->choices, choice_names(table)) << key;
  for (const NamedChoice<E>& c : table)
    EXPECT_EQ(parse(kRequired + key + " " + std::string(c.name) + "\n").choice(key, table), c.value)
        << key << " " << c.name;
}

TEST(Registry, ChoiceKeysReadTheNamesBesideTheirEnums) {
  expect_choice_key_reads("SphFormulation", sph_formulation_choices);
  expect_choice_key_reads("SmoothingLengthWeight", smoothing_length_weight_choices);
  expect_choice_key_reads("EquationOfState", equation_of_state_choices);
  expect_choice_key_reads("ArtViscScheme", viscosity_scheme_choices);
  expect_choice_key_reads("ArtCondScheme", conduction_scheme_choices);
  expect_choice_key_reads("InjectionShape", injection_shape_choices);
  expect_choice_key_reads("SnapshotFormat", snapshot_format_choices);
  EXPECT_THROW(parse_choice(sph_formulation_choices, "sph", "SphFormulation"),
               std::invalid_argument);
}

TEST(Registry, UnitDefaultsAreTheCoreUnitsExactly) {
  // default_units() forms kpc and 1e10 Msun as products of doubles (one rounding each, 1 ulp =
  // 2.2e-16 relative) while the registry's text is the correctly rounded decimal: 2 ulp allowed.
  const ParamSet p = parse(kRequired);
  const Units u = default_units();
  const double tol = 4.5e-16;
  EXPECT_NEAR(p.real("UnitLength_in_cm") / u.length_cm, 1.0, tol);
  EXPECT_NEAR(p.real("UnitMass_in_g") / u.mass_g, 1.0, tol);
  EXPECT_NEAR(p.real("UnitVelocity_in_cm_per_s") / u.velocity_cm_per_s, 1.0, tol);
}

TEST(Registry, UnknownNamesAreNotFound) {
  EXPECT_EQ(find_spec("NoSuchKey"), nullptr);
  EXPECT_EQ(find_spec("timemax"), nullptr);  // keys are case-sensitive
}

// ---------------------------------------------------------------- edit distance
TEST(EditDistance, KnownValuesAndMetricProperties) {
  EXPECT_EQ(edit_distance_icase("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance_icase("", "abc"), 3u);
  EXPECT_EQ(edit_distance_icase("abc", ""), 3u);
  EXPECT_EQ(edit_distance_icase("BoxSize", "boxsize"), 0u);
  EXPECT_EQ(edit_distance_icase("flaw", "lawn"), 2u);
  const std::vector<std::string> words = {"", "a", "TimeMax", "TimeMx", "TimeBegin", "xyz"};
  for (const auto& a : words)
    for (const auto& b : words) {
      EXPECT_EQ(edit_distance_icase(a, b), edit_distance_icase(b, a));
      EXPECT_EQ(edit_distance_icase(a, b) == 0, a == b);
      EXPECT_LE(edit_distance_icase(a, b), std::max(a.size(), b.size()));
      for (const auto& c : words)
        EXPECT_LE(edit_distance_icase(a, c), edit_distance_icase(a, b) + edit_distance_icase(b, c));
    }
}

TEST(EditDistance, NearestSpecMatchesBruteForce) {
  for (const std::string name : {"TimeMx", "desnumngb", "Kernel", "OutputDirectory", "zzz"}) {
    std::size_t best = std::string::npos;
    for (const Spec& s : registry()) best = std::min(best, edit_distance_icase(name, s.name));
    EXPECT_EQ(edit_distance_icase(name, nearest_spec(name).name), best) << name;
  }
  EXPECT_EQ(nearest_spec("TimeMx").name, "TimeMax");
  EXPECT_EQ(nearest_spec("desnumngb").name, "DesNumNgb");
}

// ---------------------------------------------------------------- parsing and getters
TEST(Parse, RequiredOnlyGivesEveryDefault) {
  const ParamSet p = parse(kRequired);
  EXPECT_EQ(p.text("InitCondFile"), "ic.hdf5");
  EXPECT_EQ(p.real("TimeMax"), 1.0);
  EXPECT_EQ(p.real("TimeBegin"), 0.0);
  EXPECT_EQ(p.text("SphFormulation"), "pressure-entropy");
  EXPECT_EQ(p.text("KernelType"), "cubic-spline");
  EXPECT_TRUE(p.flag("PeriodicBoundariesOn"));
  EXPECT_FALSE(p.flag("OutputAccelerations"));
  EXPECT_EQ(p.real("CourantFac"), 0.075);
  EXPECT_EQ(p.real("GammaAdiabatic"), 5.0 / 3.0);  // 1.6666666666666667 is the double nearest 5/3
  EXPECT_TRUE(p.given("TimeMax"));
  EXPECT_FALSE(p.given("TimeBegin"));
  EXPECT_TRUE(p.has("TimeBegin"));
  EXPECT_FALSE(p.has("BoxSize"));
  EXPECT_FALSE(p.has("DesNumNgb"));
  EXPECT_FALSE(p.has("MaxSizeTimestep"));
}

TEST(Parse, CommentsBlankLinesTabsCrlfAndNoFinalNewline) {
  const ParamSet p = parse(
      "% header comment\n"
      "\n"
      "   \t\n"
      "InitCondFile\tic\t% trailing comment\r\n"
      "OutputDir out%comment touching the value\n"
      "  TimeBegin   +0.5   \n"
      "%TimeMax 99\n"
      "TimeMax 1e1");
  EXPECT_EQ(p.text("InitCondFile"), "ic");
  EXPECT_EQ(p.text("OutputDir"), "out");
  EXPECT_EQ(p.real("TimeBegin"), 0.5);
  EXPECT_EQ(p.real("TimeMax"), 10.0);
  EXPECT_EQ(p.key_location("InitCondFile"), "run.param:4");
  EXPECT_EQ(p.key_location("TimeBegin"), "run.param:6");
  EXPECT_EQ(p.key_location("TimeMax"), "run.param:8");
  EXPECT_EQ(p.key_location("CourantFac"), "run.param");  // a default has no line
  EXPECT_EQ(p.source(), "run.param");
}

TEST(Parse, ListKeyTakesOneOrThreeValues) {
  EXPECT_EQ(parse(kRequired + "BoxSize 6\n").reals("BoxSize"), std::vector<double>{6.0});
  EXPECT_EQ(parse(kRequired + "BoxSize 1 2.5 3e0\n").reals("BoxSize"),
            (std::vector<double>{1.0, 2.5, 3.0}));
}

TEST(Parse, GivenValuesOverrideDefaults) {
  const ParamSet p = parse(kRequired +
                           "KernelType cubic-spline\nSphFormulation density-entropy\n"
                           "GradHTerms 0\nDesNumNgb 48\nCourantFac 1\nMaxSizeTimestep 0.01\n");
  EXPECT_EQ(p.text("SphFormulation"), "density-entropy");
  EXPECT_FALSE(p.flag("GradHTerms"));
  EXPECT_EQ(p.real("DesNumNgb"), 48.0);
  EXPECT_EQ(p.real("CourantFac"), 1.0);  // the upper bound of (0, 1] is allowed
  EXPECT_EQ(p.real("MaxSizeTimestep"), 0.01);
  EXPECT_TRUE(p.given("DesNumNgb"));
}

TEST(Parse, UsedListsEveryKeyWithAValueInRegistryOrder) {
  const ParamSet p = parse(kRequired + "BoxSize 1  2 3\n");
  const auto used = p.used();
  std::size_t expected = 0;
  for (const Spec& s : registry()) expected += s.presence.kind != Presence::Kind::optional;
  ASSERT_EQ(used.size(), expected + 1);  // + BoxSize, the one optional key given
  auto it = used.begin();
  for (const Spec& s : registry()) {
    if (!p.has(s.name)) continue;
    EXPECT_EQ(it->first, s.name);
    if (s.presence.kind == Presence::Kind::defaulted && !p.given(s.name)) {
      EXPECT_EQ(it->second, s.presence.text);
    }
    ++it;
  }
  const auto box =
      std::find_if(used.begin(), used.end(), [](auto& u) { return u.first == "BoxSize"; });
  EXPECT_EQ(box->second, "1 2 3");
}

TEST(Getters, ThrowLogicErrorOnUnknownKeyWrongTypeOrNoValue) {
  const ParamSet p = parse(kRequired);
  EXPECT_THROW(p.real("NoSuchKey"), std::logic_error);
  EXPECT_THROW(p.has("NoSuchKey"), std::logic_error);
  EXPECT_THROW(p.given("NoSuchKey"), std::logic_error);
  EXPECT_THROW(p.integer("TimeMax"), std::logic_error);
  EXPECT_THROW(p.text("TimeMax"), std::logic_error);
  EXPECT_THROW(p.flag("CourantFac"), std::logic_error);
  EXPECT_THROW(p.real("GradHTerms"), std::logic_error);
  EXPECT_THROW(p.reals("TimeMax"), std::logic_error);
  EXPECT_THROW(p.real("BoxSize"), std::logic_error);
  EXPECT_THROW(p.reals("BoxSize"), std::logic_error);      // optional and not given
  EXPECT_THROW(p.real("DesNumNgb"), std::logic_error);     // optional and not given
  EXPECT_NO_THROW(p.text("KernelType"));                   // choice keys read as text
  EXPECT_NO_THROW(p.text("OutputDir"));
}

// parse_value() directly, for the types that no registered key uses yet.
TEST(ParseValue, IntegerKeys) {
  const Spec n{.name = "N", .type = Type::integer, .unit = "", .presence = required(),
               .min = at_least(1.0), .max = below(100.0), .doc = "test"};
  const std::vector<std::string> ok{"64"}, plus{"+7"}, low{"0"}, high{"100"}, real{"1.5"},
      expo{"1e3"}, huge{"99999999999999999999"};
  EXPECT_EQ(std::get<long long>(parse_value(n, ok)), 64);
  EXPECT_EQ(std::get<long long>(parse_value(n, plus)), 7);
  for (const auto* bad : {&low, &high, &real, &expo, &huge})
    EXPECT_THROW(parse_value(n, *bad), std::invalid_argument) << (*bad)[0];
}

// ---------------------------------------------------------------- every error kind
TEST(Errors, UnknownKeySuggestsNearest) {
  expect_message(error_of(kRequired + "CourantFactor 0.2\n"), "run.param:4", "CourantFactor",
                 "unknown parameter; did you mean 'CourantFac'?");
  expect_message(error_of("desnumngb 32\n" + kRequired), "run.param:1", "desnumngb",
                 "(keys are case-sensitive); did you mean 'DesNumNgb'?");
}

TEST(Errors, DuplicateKeyNamesBothLines) {
  expect_message(error_of(kRequired + "\nTimeMax 2\n"), "run.param:5", "TimeMax",
                 "duplicate key (first given at line 3)");
}

TEST(Errors, WrongTypeSaysExpectedTypeAndValueSeen) {
  expect_message(error_of(kRequired + "CourantFac fast\n"), "run.param:4", "CourantFac",
                 "expected a real number, got 'fast'");
  expect_message(error_of(kRequired + "GradHTerms yes\n"), "run.param:4", "GradHTerms",
                 "expected a flag (0 or 1), got 'yes'");
  expect_message(error_of(kRequired + "GradHTerms 2\n"), "run.param:4", "GradHTerms", "got '2'");
  expect_message(error_of(kRequired + "BoxSize 1 x 3\n"), "run.param:4", "BoxSize",
                 "expected a real number, got 'x'");
  expect_message(error_of(kRequired + "TimeBegin 0.5.1\n"), "run.param:4", "TimeBegin",
                 "got '0.5.1'");
  expect_message(error_of(kRequired + "CourantFac nan\n"), "run.param:4", "CourantFac",
                 "expected a finite real number, got 'nan'");
  expect_message(error_of(kRequired + "TimeBegin inf\n"), "run.param:4", "TimeBegin", "finite");
  expect_message(error_of(kRequired + "TimeBegin 1e999\n"), "run.param:4", "TimeBegin",
                 "out of the range of a 64-bit double");
}

TEST(Errors, OutOfRangeSaysTheRange) {
  expect_message(error_of(kRequired + "CourantFac 0\n"), "run.param:4", "CourantFac",
                 "value '0' is out of range: must be in (0, 1]");
  expect_message(error_of(kRequired + "CourantFac 1.0000001\n"), "run.param:4", "CourantFac",
                 "must be in (0, 1]");
  expect_message(error_of(kRequired + "GammaAdiabatic 1\n"), "run.param:4", "GammaAdiabatic",
                 "value '1' is out of range: must be > 1");
  expect_message(error_of(kRequired + "MinSizeTimestep -1e-9\n"), "run.param:4", "MinSizeTimestep",
                 "must be >= 0");
  expect_message(error_of(kRequired + "BoxSize 1 -2 3\n"), "run.param:4", "BoxSize",
                 "value '-2' is out of range: must be > 0");
  EXPECT_NO_THROW(parse(kRequired + "MinSizeTimestep 0\n"));  // inclusive bound
}

TEST(Errors, BadChoiceListsTheChoices) {
  const std::string m = error_of(kRequired + "KernelType cubic\n");
  expect_message(m, "run.param:4", "KernelType", "bad choice 'cubic': expected one of: ");
  for (const std::string& name : kernel_names()) EXPECT_NE(m.find(name), std::string::npos) << m;
  expect_message(error_of(kRequired + "SphFormulation Pressure-Entropy\n"), "run.param:4",
                 "SphFormulation",
                 "one of: density-entropy, pressure-energy, pressure-entropy, morris96");
}

TEST(Errors, WrongNumberOfValues) {
  expect_message(error_of(kRequired + "BoxSize 1 2\n"), "run.param:4", "BoxSize",
                 "expected 1 or 3 values, got 2");
  expect_message(error_of(kRequired + "BoxSize 1 2 3 4\n"), "run.param:4", "BoxSize",
                 "expected 1 or 3 values, got 4");
  expect_message(error_of("TimeMax 1 2\n" + kRequired), "run.param:1", "TimeMax",
                 "expected 1 value, got 2");
  expect_message(error_of("OutputDir my output\n"), "run.param:1", "OutputDir",
                 "expected 1 value, got 2");
}

TEST(Errors, MissingValue) {
  expect_message(error_of(kRequired + "CourantFac   % forgot it\n"), "run.param:4", "CourantFac",
                 "missing value: expected a real number");
  expect_message(error_of(kRequired + "BoxSize\n"), "run.param:4", "BoxSize", "missing value");
}

TEST(Errors, MissingRequiredKeyHasNoLine) {
  expect_message(error_of("InitCondFile ic\nTimeMax 1\n"), "run.param", "OutputDir",
                 "required parameter is missing");
  expect_message(error_of(""), "run.param", "InitCondFile", "required parameter is missing");
}

TEST(Errors, TimeMaxBeforeTimeBeginReportedAtTimeMax) {
  expect_message(error_of("TimeMax 1\nTimeBegin 2\nInitCondFile ic\nOutputDir o\n"), "run.param:1",
                 "TimeMax", "must be >= TimeBegin (2), got 1");
  expect_message(error_of("TimeMax -1\nInitCondFile ic\nOutputDir o\n"), "run.param:1", "TimeMax",
                 "must be >= TimeBegin (0), got -1");
  EXPECT_NO_THROW(parse("TimeMax 2\nTimeBegin 2\nInitCondFile ic\nOutputDir o\n"));
}

TEST(Errors, MaxSizeTimestepBelowMinSizeTimestep) {
  expect_message(error_of(kRequired + "MinSizeTimestep 0.1\nMaxSizeTimestep 0.01\n"),
                 "run.param:5", "MaxSizeTimestep", "must be >= MinSizeTimestep (0.1), got 0.01");
}

TEST(Errors, FirstErrorInFileOrderWins) {
  expect_message(error_of("Foo 1\nCourantFac 7\n"), "run.param:1", "Foo", "unknown parameter");
}

// ---------------------------------------------------------------- files
TEST(ReadFile, ReadsTheExampleFromTestData) {
  const std::string path = std::string(PSPH_SOURCE_DIR) + "/tests/data/params/minimal.param";
  const ParamSet p = read_param_file(path);
  EXPECT_EQ(p.text("InitCondFile"), "ics/box.hdf5");
  EXPECT_EQ(p.real("TimeMax"), 2.5);
  EXPECT_EQ(p.key_location("TimeMax"), path + ":4");
}

TEST(ReadFile, EveryExampleParameterFileIsValid) {
  const std::filesystem::path dir = std::filesystem::path(PSPH_SOURCE_DIR) / "params";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no params/ directory";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".param") {
      EXPECT_NO_THROW(read_param_file(entry.path().string())) << entry.path();
    }
  }
}

TEST(ReadFile, UnreadableFileIsOneLineInputError) {
  const std::string missing = "/nonexistent-dir/run.param";
  try {
    read_param_file(missing);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": cannot open", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  EXPECT_THROW(read_param_file(std::filesystem::temp_directory_path().string()), InputError);
}

// ---------------------------------------------------------------- generated docs
TEST(Docs, ParametersMarkdownIsUpToDate) {
  const std::string path = std::string(PSPH_SOURCE_DIR) + "/docs/parameters.md";
  const std::string how =
      "regenerate it with: build/psph --print-params-markdown > docs/parameters.md";
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing; " << how;
  EXPECT_EQ(slurp(path), parameters_markdown())
      << path << " is out of date with src/params/registry.cpp; " << how;
}

TEST(Docs, MarkdownHasOneRowPerKey) {
  const std::string md = parameters_markdown();
  for (const Spec& s : registry()) EXPECT_NE(md.find("| `" + s.name + "` |"), std::string::npos);
}

TEST(Docs, PrintParamsIsAValidParameterFileWithEveryDefault) {
  // Only the required keys (commented out in the output) have to be added.
  const std::string text = print_params();
  const ParamSet p = parse(text + kRequired);
  const auto used = p.used();
  const std::map<std::string, std::string> used_text(used.begin(), used.end());
  for (const Spec& s : registry()) {
    EXPECT_NE(text.find(s.name), std::string::npos) << s.name;
    EXPECT_NE(text.find(s.doc), std::string::npos) << s.name;
    if (s.presence.kind == Presence::Kind::defaulted) {
      EXPECT_TRUE(p.given(s.name)) << s.name;
      EXPECT_EQ(used_text.at(s.name), s.presence.text);
    }
    if (s.presence.kind == Presence::Kind::optional) {
      EXPECT_FALSE(p.given(s.name)) << s.name;
    }
  }
}

}  // namespace
}  // namespace psph::params

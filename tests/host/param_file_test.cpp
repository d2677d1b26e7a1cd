// Parameter files (spec section 2): the shipped files, the format and every error.
#include "io/param_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "halftruck/model/param_fields.hpp"
#include "input_error_message.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;
using ::testing::Not;

const std::string kParamsDir = HALFTRUCK_TEST_DATA_DIR "/../../data/params/";

// Every field and both "given" flags, compared exactly.
void expect_same(const VehicleParams& actual, const VehicleParams& expected) {
    for (const ParamField& f : kParamFields) EXPECT_EQ(actual.*(f.member), expected.*(f.member)) << f.key;
    EXPECT_EQ(actual.front_bump_stiffness_given, expected.front_bump_stiffness_given);
    EXPECT_EQ(actual.rear_bump_stiffness_given, expected.rear_bump_stiffness_given);
}

std::string parse_error(const std::string& text, const VehicleParams& base = VehicleParams{}) {
    return input_error_message([&] { parse_params(text, "params.txt", base); });
}

TEST(ParamFile, ShippedPaperTruckIsTheDefault) {
    expect_same(read_param_file(kParamsDir + "paper_truck.params"), paper_truck());
}

TEST(ParamFile, ShippedDampedExampleTruckIsTheDampedExample) {
    // Read over a base that differs, so that every key must come from the file.
    VehicleParams base = damped_example_truck();
    base.sprung_mass_kg = 1.0;
    const VehicleParams p = read_param_file(kParamsDir + "damped_example_truck.params", base);
    expect_same(p, damped_example_truck());
    EXPECT_EQ(p.front_damping_nspm, 15000.0);
    EXPECT_EQ(p.rear_damping_nspm, 25000.0);
}

TEST(ParamFile, ShippedFilesNameEveryKey) {
    for (const char* name : {"paper_truck.params", "damped_example_truck.params"}) {
        // Each key present once: reading the file over an invalid base must replace it all.
        VehicleParams bad{};
        for (const ParamField& f : kParamFields)
            if (!f.given) bad.*(f.member) = -1.0e9;
        EXPECT_NO_THROW(read_param_file(kParamsDir + name, bad)) << name;
    }
}

TEST(ParamFile, EmptyTextKeepsTheBase) {
    expect_same(parse_params("", "params.txt", damped_example_truck()), damped_example_truck());
    expect_same(parse_params("# only a comment\n\n   \t\n", "p", VehicleParams{}), VehicleParams{});
}

TEST(ParamFile, KeysNotGivenKeepTheBase) {
    const VehicleParams p = parse_params("sprung_mass_kg = 8000\n", "params.txt", damped_example_truck());
    VehicleParams expected = damped_example_truck();
    expected.sprung_mass_kg = 8000.0;
    expect_same(p, expected);
}

TEST(ParamFile, AcceptsSpacingCommentsSignsExponentsCrlfAndBom) {
    const VehicleParams p = parse_params(
        "\xEF\xBB\xBF# header comment\r\n"
        "  \tsprung_mass_kg\t=\t7500   # trailing comment\r\n"
        "front_axle_x_m=+3.5\n"
        "rear_axle_x_m = -2.25\n"
        "front_stiffness_npm = 4.5e5\n"
        "rear_stiffness_npm = 7E+5\n"
        "comfort_point_x_m = .5\n"
        "gravity_mps2 = 9.80665",  // no final newline
        "params.txt");
    EXPECT_EQ(p.sprung_mass_kg, 7500.0);
    EXPECT_EQ(p.front_axle_x_m, 3.5);
    EXPECT_EQ(p.rear_axle_x_m, -2.25);
    EXPECT_EQ(p.front_stiffness_npm, 450000.0);
    EXPECT_EQ(p.rear_stiffness_npm, 700000.0);
    EXPECT_EQ(p.comfort_point_x_m, 0.5);
    EXPECT_EQ(p.gravity_mps2, 9.80665);
}

TEST(ParamFile, BumpStiffnessSetsItsGivenFlag) {
    const VehicleParams p = parse_params("rear_bump_stiffness_npm = 1.5e6\n", "params.txt");
    EXPECT_TRUE(p.rear_bump_stiffness_given);
    EXPECT_FALSE(p.front_bump_stiffness_given);
    EXPECT_EQ(p.rear_bump_stiffness(), 1.5e6);
    EXPECT_EQ(p.front_bump_stiffness(), 10.0 * p.front_stiffness_npm);
}

TEST(ParamFile, ValueThatIsNotANumberNamesLineKeyAndValue) {
    const std::string prefix = "# comment\n\n\n\n\n\n";  // puts the bad line on line 7
    EXPECT_EQ(parse_error(prefix + "front_stiffness_npm = abc\n"),
              "params.txt:7: key 'front_stiffness_npm': value 'abc' is not a number");
    for (const char* bad : {"1.0abc", "0x10", "1,5", "1.0 2.0", "--1", "+-1", "e5", "+"}) {
        const std::string message = parse_error(prefix + "front_stiffness_npm = " + bad + "\n");
        EXPECT_THAT(message, HasSubstr("params.txt:7: key 'front_stiffness_npm': value '" + std::string(bad) +
                                       "' is not a number"));
    }
}

TEST(ParamFile, EmptyValueIsAnError) {
    EXPECT_EQ(parse_error("gravity_mps2 =\n"), "params.txt:1: key 'gravity_mps2': value '' is not a number");
    EXPECT_EQ(parse_error("gravity_mps2 = # none\n"),
              "params.txt:1: key 'gravity_mps2': value '' is not a number");
}

TEST(ParamFile, NonFiniteValuesAreErrors) {
    for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity"}) {
        EXPECT_EQ(
            parse_error(std::string("sprung_mass_kg = ") + bad),
            "params.txt:1: key 'sprung_mass_kg': value '" + std::string(bad) + "' is not a finite number");
    }
    EXPECT_EQ(parse_error("pitch_inertia_kgm2 = 1e999"),
              "params.txt:1: key 'pitch_inertia_kgm2': value '1e999' is out of range");
}

TEST(ParamFile, UnknownKeySuggestsTheClosest) {
    const std::string message = parse_error("\n\nsprung_mass = 7000\n");
    EXPECT_THAT(message, HasSubstr("params.txt:3: unknown key 'sprung_mass'"));
    EXPECT_THAT(message, HasSubstr("did you mean 'sprung_mass_kg'?"));
}

TEST(ParamFile, UnknownKeyFarFromAllListsTheKnownKeys) {
    const std::string message = parse_error("wheel_count = 4\n");
    EXPECT_THAT(message, HasSubstr("params.txt:1: unknown key 'wheel_count' (known keys:"));
    for (const ParamField& f : kParamFields) EXPECT_THAT(message, HasSubstr(f.key));
}

TEST(ParamFile, RepeatedKeyNamesBothLines) {
    EXPECT_EQ(parse_error("# truck\nsprung_mass_kg = 7000\n\n\n\n\n\n\nsprung_mass_kg = 7100\n"),
              "params.txt:9: key 'sprung_mass_kg' repeated (first given on line 2)");
}

TEST(ParamFile, LineWithoutEqualsSignIsAnError) {
    EXPECT_EQ(parse_error("\n\n\nfoo\n"), "params.txt:4: expected 'key = value', got 'foo'");
    EXPECT_EQ(parse_error("= 5\n"), "params.txt:1: expected 'key = value', got '= 5'");
    EXPECT_EQ(parse_error("sprung mass kg 7000 # no equals\n"),
              "params.txt:1: expected 'key = value', got 'sprung mass kg 7000'");
}

TEST(ParamFile, CheckFailureNamesTheLineWhereTheKeyWasSet) {
    const std::string message = parse_error("# truck\n\n\nrear_axle_x_m = 0.5\n");
    EXPECT_THAT(message,
                HasSubstr("params.txt:4: parameter 'rear_axle_x_m' = 0.5: the CG must lie strictly between"));
}

TEST(ParamFile, CheckFailuresOfEachRule) {
    EXPECT_EQ(parse_error("front_stiffness_npm = 0\n"),
              "params.txt:1: parameter 'front_stiffness_npm' = 0: must be finite and greater than zero");
    EXPECT_EQ(parse_error("\nrear_damping_nspm = -1\n"),
              "params.txt:2: parameter 'rear_damping_nspm' = -1: must be finite and not negative");
    EXPECT_THAT(
        parse_error("front_axle_x_m = -0.1\n"),
        HasSubstr("params.txt:1: parameter 'front_axle_x_m' = -0.1: the CG must lie strictly between"));
}

TEST(ParamFile, CheckFailureOfTheBaseHasNoLine) {
    VehicleParams base{};
    base.sprung_mass_kg = -1.0;
    EXPECT_EQ(parse_error("gravity_mps2 = 9.81\n", base),
              "params.txt: parameter 'sprung_mass_kg' = -1: must be finite and greater than zero");
}

TEST(ParamFile, DerivedBumpStiffnessBlamesTheSpring) {
    // A spring of 1e308 N/m once gave a derived bump-stop stiffness of inf;
    // it is now beyond the spring's plausible range, named as written.
    EXPECT_EQ(parse_error("\nfront_stiffness_npm = 1e308\n"),
              "params.txt:2: parameter 'front_stiffness_npm' = 1e308: above the plausible maximum of "
              "10000000000 N/m "
              "(the range 0.001 to 10000000000 N/m: docs/model.md)");
    // A spring in range whose derived bump stop is not: the spring's line.
    VehicleParams base = paper_truck();
    base.rear_bump_clearance_m = 0.08;
    const std::string message =
        parse_error("\n\nrear_stiffness_npm = 9e9\nrear_bump_stiffness_npm = 2e11\n", base);
    EXPECT_EQ(message,
              "params.txt:4: parameter 'rear_bump_stiffness_npm' = 2e11: above the plausible maximum of "
              "100000000000 N/m "
              "(the range 0 to 100000000000 N/m: docs/model.md)");
}

TEST(ParamFile, AValueBeyondItsPlausibleRangeIsNamedAsGivenWithTheLimit) {
    // Once: "parameter 'front_stiffness_npm' = -nan: ... outside the range of the scalar".
    EXPECT_EQ(parse_error("# truck\nsprung_mass_kg = 1e308\n"),
              "params.txt:2: parameter 'sprung_mass_kg' = 1e308: above the plausible maximum of 1000000 kg "
              "(the range 0.001 to 1000000 kg: docs/model.md)");
    EXPECT_EQ(parse_error("gravity_mps2 = 981\n"),
              "params.txt:1: parameter 'gravity_mps2' = 981: above the plausible maximum of 100 m/s^2 "
              "(the range 0 to 100 m/s^2: docs/model.md)");
    EXPECT_EQ(
        parse_error("front_unsprung_mass_kg = 1E-4\n"),
        "params.txt:1: parameter 'front_unsprung_mass_kg' = 1E-4: below the plausible minimum of 0.001 kg "
        "(the range 0.001 to 1000000 kg: docs/model.md)");
}

TEST(ParamFile, BinaryInputGivesAOneLinePrintableMessage) {
    const std::string junk("\x00\xff\x01\x7f garbage", 12);
    const std::string message = parse_error(junk + "\nsprung_mass_kg = 1\n");
    EXPECT_THAT(message,
                HasSubstr("params.txt:1: expected 'key = value', got '\\x00\\xff\\x01\\x7f garbage'"));
    EXPECT_THAT(message, Not(HasSubstr("\n")));
    const std::string in_value = parse_error(std::string("gravity_mps2 = 9\x00\x81", 18));
    EXPECT_THAT(in_value, HasSubstr("value '9\\x00\\x81' is not a number"));
}

TEST(ParamFile, HugeLineGivesAShortMessage) {
    const std::string message = parse_error("sprung_mass_kg = " + std::string(1 << 20, '7') + "x\n");
    EXPECT_THAT(message, HasSubstr("params.txt:1: key 'sprung_mass_kg': value '777"));
    EXPECT_THAT(message, HasSubstr("...' is not a number"));
    EXPECT_LT(message.size(), 200u);
    const std::string key_message = parse_error(std::string(1 << 20, 'k') + " = 1\n");
    EXPECT_THAT(key_message, HasSubstr("params.txt:1: unknown key 'kkk"));
    EXPECT_LT(key_message.size(), 1000u);
}

TEST(ParamFile, ManyLinesParse) {
    std::string text;
    for (int i = 0; i < 100000; ++i) text += "# comment line\n";
    text += "sprung_mass_kg = 6000\n";
    EXPECT_EQ(parse_params(text, "params.txt").sprung_mass_kg, 6000.0);
    EXPECT_THAT(parse_error(text + "x\n"), HasSubstr("params.txt:100002: expected 'key = value', got 'x'"));
}

TEST(ParamFile, MissingFileNamesThePathAndTheReason) {
    const std::string path = HALFTRUCK_TEST_DATA_DIR "/no_such_file.params";
    EXPECT_EQ(input_error_message([&] { read_param_file(path); }),
              "cannot open '" + path + "': No such file or directory");
}

TEST(ParamFile, DirectoryIsAnError) {
    const std::string message = input_error_message([] { read_param_file(HALFTRUCK_TEST_DATA_DIR); });
    EXPECT_THAT(message, HasSubstr(HALFTRUCK_TEST_DATA_DIR));
    EXPECT_THAT(message, HasSubstr("cannot"));
}

TEST(ParamFile, FileErrorsNameTheFile) {
    const std::string path = HALFTRUCK_TEST_DATA_DIR "/params/bad_value.params";
    EXPECT_EQ(input_error_message([&] { read_param_file(path); }),
              path + ":3: key 'rear_stiffness_npm': value '700k' is not a number");
}

TEST(ParamFormat, WritesEveryKeyAndCommentsTheDefaultBumpStops) {
    const std::string text = format_params(paper_truck());
    for (const ParamField& f : kParamFields) {
        if (f.given)
            EXPECT_THAT(text, Not(HasSubstr(std::string("\n") + f.key + " =")));
        else
            EXPECT_THAT(text, HasSubstr(std::string(f.key) + " = ")) << f.key;
    }
    EXPECT_THAT(text, HasSubstr("sprung_mass_kg = 7000\n"));
    EXPECT_THAT(text, HasSubstr("front_axle_x_m = 3.2\n"));
    EXPECT_THAT(text, HasSubstr("front_tire_stiffness_npm = 3000000\n"));
    EXPECT_THAT(text,
                HasSubstr("# front_bump_stiffness_npm not given: defaults to 10 x front_stiffness_npm\n"));
    EXPECT_THAT(text,
                HasSubstr("# rear_bump_stiffness_npm not given: defaults to 10 x rear_stiffness_npm\n"));
}

TEST(ParamFormat, RoundTripsExactly) {
    VehicleParams p = damped_example_truck();
    p.sprung_mass_kg = 0.1 + 0.2;
    p.pitch_inertia_kgm2 = 1.0 / 3.0;
    p.rear_axle_x_m = -1.0e-300;
    p.comfort_point_z_m = -0.0;
    p.comfort_point_x_m = 1.0e-5;
    p.gravity_mps2 = 12.345678901234567;  // digits a shorter form would lose, within the plausible ranges
    p.rear_stiffness_npm = 9.87654321012345e9;
    p.front_bump_stiffness_npm = 1234567.891;
    p.front_bump_stiffness_given = true;
    const std::string text = format_params(p);
    EXPECT_THAT(text, HasSubstr("front_bump_stiffness_npm = 1234567.891\n"));
    expect_same(parse_params(text, "formatted"), p);
    expect_same(parse_params(format_params(paper_truck()), "formatted"), paper_truck());
}

}  // namespace
}  // namespace halftruck::host

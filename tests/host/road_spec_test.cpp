// The command line's road SPEC (spec section 8): kinds, defaults and every error.
#include "road/road_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "input_error_message.hpp"

namespace halftruck::host {
namespace {

using ::testing::HasSubstr;
using testing::input_error_message;

std::string spec_error(const std::string& spec) {
    return input_error_message([&] { parse_road_spec(spec); });
}

TEST(RoadSpec, Flat) {
    const RoadSpec r = parse_road_spec("flat");
    EXPECT_EQ(r.kind, RoadKind::flat);
    EXPECT_EQ(r.text, "flat");
    EXPECT_EQ(describe_road(r), "flat");
}

TEST(RoadSpec, FlatTakesNoParameters) {
    EXPECT_EQ(spec_error("flat:height=0.1"), "road-spec 'flat:height=0.1': 'flat' takes no parameters");
    EXPECT_EQ(spec_error("flat:"), "road-spec 'flat:': 'flat' takes no parameters");
}

TEST(RoadSpec, HalfSine) {
    const RoadSpec r = parse_road_spec("half-sine:height=0.1,length=2.5,start=3");
    EXPECT_EQ(r.kind, RoadKind::half_sine);
    EXPECT_EQ(r.height_m, 0.1);
    EXPECT_EQ(r.length_m, 2.5);
    EXPECT_EQ(r.start_m, 3.0);
    EXPECT_EQ(r.text, "half-sine:height=0.1,length=2.5,start=3");
    EXPECT_EQ(describe_road(r), "half-sine height=0.1 m length=2.5 m start=3 m");
}

TEST(RoadSpec, HalfSineDefaultsAndAnyKeyOrder) {
    const RoadSpec r = parse_road_spec("half-sine:length=1,height=-0.05");  // a pothole
    EXPECT_EQ(r.height_m, -0.05);
    EXPECT_EQ(r.length_m, 1.0);
    EXPECT_EQ(r.start_m, 1.0);  // spec section 8 (assumed)
    EXPECT_EQ(describe_road(r), "half-sine height=-0.05 m length=1 m start=1 m");
}

TEST(RoadSpec, TrapezoidDefaultRampIsAThirdOfTheLength) {
    const RoadSpec r = parse_road_spec("trapezoid:height=0.08,length=3");
    EXPECT_EQ(r.kind, RoadKind::trapezoid);
    EXPECT_EQ(r.ramp_m, 1.0);
    EXPECT_EQ(r.start_m, 1.0);
    EXPECT_EQ(describe_road(r), "trapezoid height=0.08 m length=3 m ramp=1 m start=1 m");
}

TEST(RoadSpec, TrapezoidRampGivenIncludingItsLimits) {
    EXPECT_EQ(parse_road_spec("trapezoid:height=0.1,length=2,ramp=0.25,start=-4").ramp_m, 0.25);
    EXPECT_EQ(parse_road_spec("trapezoid:height=0.1,length=2,ramp=0.25,start=-4").start_m, -4.0);
    EXPECT_EQ(parse_road_spec("trapezoid:height=0.1,length=2,ramp=0").ramp_m, 0.0);
    EXPECT_EQ(parse_road_spec("trapezoid:height=0.1,length=2,ramp=1").ramp_m, 1.0);
}

TEST(RoadSpec, TrapezoidRampOutOfRange) {
    EXPECT_EQ(spec_error("trapezoid:height=0.1,length=2,ramp=1.5"),
              "road-spec 'trapezoid:height=0.1,length=2,ramp=1.5': ramp 1.5 must satisfy 0 <= ramp <= "
              "length/2 (1)");
    EXPECT_THAT(spec_error("trapezoid:height=0.1,length=2,ramp=-0.1"),
                HasSubstr("ramp -0.1 must satisfy 0 <= ramp <= length/2"));
}

TEST(RoadSpec, MissingHeightOrLength) {
    EXPECT_EQ(spec_error("half-sine:height=0.1"), "road-spec 'half-sine:height=0.1': missing 'length'");
    EXPECT_EQ(spec_error("trapezoid:length=2"), "road-spec 'trapezoid:length=2': missing 'height'");
    EXPECT_EQ(spec_error("half-sine"), "road-spec 'half-sine': missing 'height'");
}

TEST(RoadSpec, LengthMustBePositive) {
    EXPECT_EQ(spec_error("half-sine:height=0.1,length=0"),
              "road-spec 'half-sine:height=0.1,length=0': length must be greater than zero, got 0");
    EXPECT_THAT(spec_error("trapezoid:height=0.1,length=-2"),
                HasSubstr("length must be greater than zero, got -2"));
}

TEST(RoadSpec, UnknownKind) {
    EXPECT_EQ(spec_error("bump:height=1"),
              "road-spec 'bump:height=1': unknown road kind 'bump' (known: flat, half-sine, trapezoid)");
    EXPECT_THAT(spec_error(""), HasSubstr("unknown road kind ''"));
    EXPECT_THAT(spec_error("Flat"), HasSubstr("unknown road kind 'Flat'"));
}

TEST(RoadSpec, UnknownKey) {
    EXPECT_EQ(spec_error("half-sine:height=0.1,length=1,ramp=0.2"),
              "road-spec 'half-sine:height=0.1,length=1,ramp=0.2': unknown key 'ramp' for half-sine "
              "(known: height, length, start)");
    EXPECT_THAT(spec_error("trapezoid:height=0.1,width=1"),
                HasSubstr("unknown key 'width' for trapezoid (known: height, length, ramp, start)"));
}

TEST(RoadSpec, RepeatedKey) {
    EXPECT_EQ(spec_error("half-sine:height=0.1,length=1,height=0.2"),
              "road-spec 'half-sine:height=0.1,length=1,height=0.2': 'height' repeated");
}

TEST(RoadSpec, ItemThatIsNotKeyEqualsValue) {
    EXPECT_THAT(spec_error("half-sine:height"), HasSubstr("expected 'key=value', got 'height'"));
    EXPECT_THAT(spec_error("half-sine:height=0.1,,length=1"), HasSubstr("expected 'key=value', got ''"));
    EXPECT_THAT(spec_error("half-sine:height=0.1,length=1,"), HasSubstr("expected 'key=value', got ''"));
    EXPECT_THAT(spec_error("half-sine:"), HasSubstr("expected 'key=value', got ''"));
    EXPECT_THAT(spec_error("half-sine:=1"), HasSubstr("expected 'key=value', got '=1'"));
}

TEST(RoadSpec, ValueThatIsNotANumber) {
    EXPECT_EQ(spec_error("half-sine:height=1.0abc,length=1"),
              "road-spec 'half-sine:height=1.0abc,length=1': height: value '1.0abc' is not a number");
    EXPECT_THAT(spec_error("half-sine:height=,length=1"), HasSubstr("height: value '' is not a number"));
    EXPECT_THAT(spec_error("half-sine:height=0.1,length=nan"),
                HasSubstr("length: value 'nan' is not a finite number"));
    EXPECT_THAT(spec_error("half-sine:height=inf,length=1"),
                HasSubstr("height: value 'inf' is not a finite number"));
    EXPECT_THAT(spec_error("trapezoid:height=0.1,length=1,start=1e999"),
                HasSubstr("start: value '1e999' is out of range"));
    EXPECT_THAT(spec_error("half-sine:height=0.1,length=1=2"),
                HasSubstr("length: value '1=2' is not a number"));
}

TEST(RoadSpec, WhitespaceIsNotAllowed) {
    EXPECT_EQ(spec_error("half-sine:height=0.1, length=1"),
              "road-spec 'half-sine:height=0.1, length=1': whitespace is not allowed");
    EXPECT_THAT(spec_error(" flat"), HasSubstr("whitespace is not allowed"));
}

TEST(RoadSpec, BinaryOrHugeSpecGivesAShortPrintableMessage) {
    const std::string message = spec_error(std::string("half-sine:height=\x01\xfe", 19));
    EXPECT_THAT(message, HasSubstr("height: value '\\x01\\xfe' is not a number"));
    const std::string huge = spec_error("half-sine:height=" + std::string(1 << 20, '9') + "x,length=1");
    EXPECT_THAT(huge, HasSubstr("height: value '999"));
    EXPECT_LT(huge.size(), 300u);
}

}  // namespace
}  // namespace halftruck::host

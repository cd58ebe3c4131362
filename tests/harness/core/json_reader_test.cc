#include "harness/core/json_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace solobench::core {

// A struct read through its visitor, as the project's file formats are.
struct Leg {
  std::string name;
  double length_m = 0.16;
};
struct Shape {
  std::array<double, 2> lags{};
  double duty = 0.5;
  int motors = 1;
  uint64_t seed = 1;
  bool mirrored = false;
  std::vector<Leg> legs;
  Leg spare;
  std::optional<Leg> extra;
  std::string gait = "trot";
};

template <class V>
void Visit(Leg& s, V& v) {
  v.Required("name", s.name);
  v("length_m", s.length_m, Range::Positive());
}

template <class V>
void Visit(Shape& s, V& v) {
  v.Required("lags", s.lags, Range::HalfOpen(0, 1));
  v.Required("duty", s.duty, Range::Closed(0.05, 0.95));
  v("motors", s.motors, Range::AtLeast(1));
  v("seed", s.seed, Range::AtLeast(0));
  v("mirrored", s.mirrored);
  v("legs", s.legs);
  v("spare", s.spare);
  v("extra", s.extra);
  v.OneOf("gait", s.gait, {"trot", "leap"});
  v.Skip("comment");
  v.After([&s](JsonReader& r, const std::string& ptr) {
    if (s.lags[0] != 0) r.Error(Pointer(ptr, "lags") + "/0", "0 (the reference)", "not 0");
  });
}

namespace {

// The lines reading `text` as a Shape gives, or "read" with the shape in *out.
std::string Read(const std::string& text, Shape* out = nullptr) {
  JsonReader r("f.json");
  Shape s;
  ReadObject(r, Json::parse(text), "", s);
  if (out != nullptr) *out = s;
  return r.errors().empty() ? "read" : Join(r.errors(), "\n");
}

TEST(JsonReader, ReadsEveryFieldThroughTheVisitor) {
  Shape s;
  EXPECT_EQ(Read(R"({"comment": "x", "lags": [0, 0.5], "duty": 0.6, "motors": 2, "seed": 7,
                     "mirrored": true, "legs": [{"name": "FL"}, {"name": "FR", "length_m": 0.2}],
                     "spare": {"name": "HL"}, "extra": {"name": "HR"}, "gait": "leap"})",
                 &s),
            "read");
  EXPECT_EQ(s.lags, (std::array<double, 2>{0, 0.5}));
  EXPECT_EQ(s.duty, 0.6);
  EXPECT_EQ(s.motors, 2);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_TRUE(s.mirrored);
  ASSERT_EQ(s.legs.size(), 2u);
  EXPECT_EQ(s.legs[0].length_m, 0.16);  // optional, left out: the default
  EXPECT_EQ(s.legs[1].length_m, 0.2);
  EXPECT_EQ(s.spare.name, "HL");
  ASSERT_TRUE(s.extra.has_value());
  EXPECT_EQ(s.extra->name, "HR");
  EXPECT_EQ(s.gait, "leap");
  Shape defaults;
  EXPECT_EQ(Read(R"({"lags": [0, 0.5], "duty": 0.6})", &defaults), "read");
  EXPECT_FALSE(defaults.extra.has_value());  // optional keys left out keep their defaults
  EXPECT_EQ(defaults.gait, "trot");
  EXPECT_EQ(defaults.motors, 1);
}

TEST(JsonReader, UnknownKeysNameTheAllowedOnes) {
  EXPECT_EQ(Read(R"({"lags": [0, 0.5], "duty": 0.6, "dutty": 1})"),
            "f.json: /dutty: expected one of the keys lags, duty, motors, seed, mirrored, legs, "
            "spare, extra, gait, comment, got unknown key \"dutty\"");
}

TEST(JsonReader, MissingRequiredKeysSayWhatTheyExpect) {
  EXPECT_EQ(Read(R"({"spare": {}})"),
            "f.json: /spare/name: expected string, got missing key\n"
            "f.json: /lags: expected an array of 2 numbers in [0, 1), got missing key\n"
            "f.json: /duty: expected number in [0.05, 0.95], got missing key");
}

TEST(JsonReader, WrongTypesAndRangesAllAtOnceInFileOrder) {
  EXPECT_EQ(Read(R"({"mirrored": 1, "duty": 0.99, "lags": [0, 1.0], "motors": 1.5,
                     "seed": -1, "legs": [{"name": 3, "length_m": 0}], "spare": [],
                     "extra": {"length_m": -1}, "gait": "gallop"})"),
            "f.json: /mirrored: expected boolean, got 1\n"
            "f.json: /duty: expected number in [0.05, 0.95], got 0.99\n"
            "f.json: /lags/1: expected number in [0, 1), got 1.0\n"
            "f.json: /motors: expected integer >= 1, got 1.5\n"
            "f.json: /seed: expected integer >= 0, got -1\n"
            "f.json: /legs/0/name: expected string, got 3\n"
            "f.json: /legs/0/length_m: expected number > 0, got 0\n"
            "f.json: /spare: expected an object, got an array\n"
            "f.json: /extra/length_m: expected number > 0, got -1\n"
            "f.json: /extra/name: expected string, got missing key\n"
            "f.json: /gait: expected one of \"trot\", \"leap\", got string \"gallop\"");
}

TEST(JsonReader, ArraysOfAFixedSizeAndNumbersThatDoNotFit) {
  EXPECT_EQ(Read(R"({"lags": [0], "duty": 0.5, "motors": 3000000000})"),
            "f.json: /lags: expected an array of 2 numbers in [0, 1), got an array of 1 item\n"
            "f.json: /motors: expected integer >= 1, got 3000000000");
}

TEST(JsonReader, ChecksAcrossFieldsRunAfterTheObject) {
  EXPECT_EQ(Read(R"({"lags": [0.25, 0.5], "duty": 0.5})"),
            "f.json: /lags/0: expected 0 (the reference), got not 0");
}

TEST(JsonReader, NotAnObject) {
  EXPECT_EQ(Read("[1]"), "f.json: expected an object, got an array");
}

TEST(JsonReader, ValuesAreDescribedByKind) {
  JsonReader r("f.json");
  EXPECT_EQ(r.OneOf("trot", "/gait", {"trot", "leap"}), 0u);
  EXPECT_EQ(r.OneOf("gallop", "/gait", {"trot", "leap"}), std::nullopt);
  EXPECT_EQ(r.String("", "/file", true), std::nullopt);
  EXPECT_EQ(r.Number(Json::object(), "/x"), std::nullopt);
  EXPECT_EQ(r.Integer(true, "/n", Range::AtLeast(0)), std::nullopt);
  EXPECT_EQ(r.Integer(4, "/n", Range::Closed(1, 4)), 4);
  EXPECT_EQ(Join(r.errors(), "\n"),
            "f.json: /gait: expected one of \"trot\", \"leap\", got string \"gallop\"\n"
            "f.json: /file: expected a non-empty string, got string \"\"\n"
            "f.json: /x: expected number, got an object\n"
            "f.json: /n: expected integer >= 0, got boolean true");
  try {
    r.ThrowIfErrors<std::invalid_argument>();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), Join(r.errors(), "\n"));
  }
}

TEST(JsonReader, PointersEscapeTheirTokens) {
  EXPECT_EQ(Pointer("/a", "b/c~d"), "/a/b~1c~0d");
  EXPECT_EQ(Pointer("", size_t{3}), "/3");
  EXPECT_EQ(Range::Positive().Text(false), "number > 0");
  EXPECT_EQ(Range::Closed(-0.5, 0.5).Text(false), "number in [-0.5, 0.5]");
}

TEST(JsonReader, ParseListsDuplicateKeys) {
  Names duplicates;
  const Json j = ParseJson(R"({"a": [{"b": 1, "b": 2}], "a": 3})", &duplicates);
  EXPECT_EQ(duplicates, (Names{"/a/0/b", "/a"}));
  EXPECT_EQ(j.at("a"), 3);
  EXPECT_THROW(ParseJson("{", &duplicates), JsonTextError);
}

TEST(JsonReader, ReadTextSaysWhyAFileCannotBeRead) {
  const std::filesystem::path dir = ::testing::TempDir();
  std::string error;
  EXPECT_EQ(ReadText((dir / "solobench_no_such_file.json").string(), &error), "");
  EXPECT_EQ(error, "no such file");
  error.clear();
  EXPECT_EQ(ReadText(dir.string(), &error), "");
  EXPECT_EQ(error, "a directory");
  const auto file = dir / "solobench_json_reader_test.json";
  std::ofstream(file) << "{}";
  error.clear();
  EXPECT_EQ(ReadText(file.string(), &error), "{}");
  EXPECT_EQ(error, "");
  std::filesystem::remove(file);
}

TEST(JsonReader, ReadTextRefusesDevicesAndFilesOverTheLimit) {
  std::string error;
  EXPECT_EQ(ReadText("/dev/zero", &error), "");  // would read without end
  EXPECT_EQ(error, "not a regular file");
  const auto file = std::filesystem::path(::testing::TempDir()) / "solobench_json_big.json";
  std::ofstream(file) << std::string(2500, ' ');
  error.clear();
  EXPECT_EQ(ReadText(file.string(), &error, 2000), "");
  EXPECT_EQ(error, "a file of 2500 bytes (at most 2000 are read)");
  error.clear();
  EXPECT_EQ(ReadText(file.string(), &error, 2500).size(), 2500u);
  EXPECT_EQ(error, "");
  std::ofstream(file, std::ios::trunc).flush();
  EXPECT_EQ(ReadText(file.string(), &error), "");  // empty is not an error of reading
  EXPECT_EQ(error, "");
  std::filesystem::remove(file);
}

std::string ParseProblem(const std::string& text, int max_depth = kMaxJsonDepth) {
  try {
    ParseJson(text, nullptr, max_depth);
  } catch (const JsonTextError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReader, ParseNamesEmptyTextAndNumbersOutOfRange) {
  EXPECT_EQ(ParseProblem(""), "an empty file");
  EXPECT_EQ(ParseProblem(" \n\t "), "an empty file");
  EXPECT_EQ(ParseProblem("[1e999]"), "number overflow parsing '1e999'");
  EXPECT_EQ(ParseProblem("{\"a\": }"),
            "parse error at line 1, column 7: syntax error while parsing value - unexpected '}'; "
            "expected '[', '{', or a literal");
}

TEST(JsonReader, ParseRefusesNestingDeeperThanTheLimitSayingWhere) {
  EXPECT_EQ(ParseProblem("[[[1]]]", 3), "");
  EXPECT_EQ(ParseProblem("{\"a\":\n [[[1]]]}", 3),
            "nesting deeper than 3 levels at line 2, column 4");
  // brackets inside strings, escaped quotes included, are not nesting
  EXPECT_EQ(ParseProblem(R"(["[[[\"[[[", "{{{"])", 1), "");
  // far deeper than the stack allows when parsed recursively: refused in one linear pass
  const int depth = 200000;
  EXPECT_EQ(ParseProblem(std::string(depth, '[') + std::string(depth, ']')),
            "nesting deeper than 64 levels at line 1, column 65");
}

TEST(JsonReader, ReadJsonFileNamesTheFileAndWhy) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "solobench_json_empty.json";
  std::ofstream(file, std::ios::trunc).flush();
  try {
    ReadJsonFile(file.string());
    ADD_FAILURE() << "an empty file parsed";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": expected valid JSON, got an empty file");
  }
  std::filesystem::remove(file);
  try {
    ReadJsonFile(file.string());
    ADD_FAILURE() << "a missing file read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ": expected a readable file, got no such file");
  }
}

}  // namespace
}  // namespace solobench::core

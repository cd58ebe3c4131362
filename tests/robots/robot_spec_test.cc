#include "robots/robot_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include "harness/core/json_reader.h"

namespace solobench::robots {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const fs::path kRobotsDir = fs::path(SOLOBENCH_SOURCE_DIR) / "robots";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The text of <joint name="name" ...> ... </joint> in a URDF.
std::string JointBlock(const std::string& urdf, const std::string& name) {
  const size_t begin = urdf.find("<joint name=\"" + name + "\"");
  if (begin == std::string::npos) return "";
  return urdf.substr(begin, urdf.find("</joint>", begin) - begin);
}

// The numeric attribute `attribute="..."` in `text`, NaN when absent.
double Attribute(const std::string& text, const std::string& attribute) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("\\b" + attribute + "=\"([^\"]+)\""))) return NAN;
  return std::stod(m[1]);
}

double UrdfMass(const std::string& name) {
  const std::string urdf = ReadFile(kRobotsDir / name / (name + ".urdf"));
  static const std::regex kMass(R"re(<mass value="([^"]+)")re");
  double total = 0;
  for (std::sregex_iterator it(urdf.begin(), urdf.end(), kMass), end; it != end; ++it) {
    total += std::stod((*it)[1]);
  }
  return total;
}

TEST(ShippedRobotsTest, EachLoadsWithItsJointCount) {
  const std::map<std::string, size_t> joints = {{"solo8", 8}, {"solo9", 9}, {"solo12", 12}};
  for (const auto& [name, count] : joints) {
    SCOPED_TRACE(name);
    const RobotSpec spec = LoadRobotByName(kRobotsDir, name);
    EXPECT_EQ(spec.name, name);
    EXPECT_EQ(spec.joint_order.size(), count);
    EXPECT_EQ(spec.actuators.size(), count);
    EXPECT_EQ(spec.default_pose_rad.size(), count);
    EXPECT_TRUE(spec.urdf.is_absolute());
    EXPECT_TRUE(fs::is_regular_file(spec.urdf));
    EXPECT_TRUE(spec.dir.is_absolute());
    EXPECT_EQ(spec.feet.size(), 4u);
    EXPECT_EQ(spec.feet[0].link, "FL_FOOT");
    EXPECT_DOUBLE_EQ(spec.feet[3].radius_m, 0.017);
    EXPECT_FALSE(spec.assumptions.empty());
    ASSERT_FALSE(spec.variants.empty());
    EXPECT_EQ(spec.variants[0].name, "default");
    EXPECT_TRUE(spec.variants[0].joints.empty());
    EXPECT_NEAR(spec.actuators.at("FL_HFE").TorqueLimit(), 2.7, 1e-12);
  }
}

TEST(ShippedRobotsTest, Solo9HasFixedAndFreeWaistVariants) {
  const RobotSpec spec = LoadRobotByName(kRobotsDir, "solo9");
  ASSERT_EQ(spec.variants.size(), 3u);
  EXPECT_EQ(spec.variants[1].name, "fixed");
  EXPECT_EQ(spec.variants[2].name, "free");
  const JointOverride& fixed = spec.Variant("fixed").joints.at("waist");
  EXPECT_EQ(fixed.mode, JointMode::kLocked);
  EXPECT_EQ(fixed.locked_angle_rad, 0);
  EXPECT_EQ(spec.Variant("free").joints.at("waist").mode, JointMode::kPassive);
  EXPECT_EQ(spec.joint_order[4], "waist");
  EXPECT_NEAR(spec.actuators.at("waist").TorqueLimit(), 5.2539, 1e-4);
  EXPECT_EQ(spec.actuators.at("waist").motors, 2);
  EXPECT_EQ(spec.termination_contact_sets.at("base"),
            (std::vector<std::string>{"base_front", "base_rear"}));
  try {
    spec.Variant("floppy");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "robot \"solo9\" has no variant \"floppy\"; its variants: default, fixed, free");
  }
}

TEST(ShippedRobotsTest, UrdfMassesMatchTheErdTotals) {
  EXPECT_NEAR(UrdfMass("solo8"), 2.17785, 0.01 * 2.17785);
  EXPECT_NEAR(UrdfMass("solo12"), 2.5, 0.01 * 2.5);
  EXPECT_NEAR(UrdfMass("solo9") - UrdfMass("solo8"), 0.4, 0.05);
}

// The URDF's joint limits and dynamics must say what robot.json says, and the default pose
// must lie inside the position limits.
TEST(ShippedRobotsTest, UrdfJointsAgreeWithRobotJson) {
  for (const std::string name : {"solo8", "solo9", "solo12"}) {
    const RobotSpec spec = LoadRobotByName(kRobotsDir, name);
    const std::string urdf = ReadFile(spec.urdf);
    for (const auto& joint : spec.joint_order) {
      SCOPED_TRACE(name + " " + joint);
      const std::string block = JointBlock(urdf, joint);
      ASSERT_FALSE(block.empty());
      const ActuatorSpec& a = spec.actuators.at(joint);
      EXPECT_NEAR(Attribute(block, "effort"), a.TorqueLimit(), 1e-6);
      EXPECT_NEAR(Attribute(block, "velocity"), a.velocity_limit_rad_s, 1e-9);
      EXPECT_NEAR(Attribute(block, "damping"), a.damping_Nm_s_per_rad, 1e-9);
      EXPECT_NEAR(Attribute(block, "friction"), a.friction_Nm, 1e-9);
      const double q = spec.default_pose_rad.at(joint);
      if (!std::isnan(Attribute(block, "lower"))) {
        EXPECT_GE(q, Attribute(block, "lower"));
        EXPECT_LE(q, Attribute(block, "upper"));
      }
    }
  }
}

TEST(ShippedRobotsTest, DefaultHeightPutsTheFootSpheresOnTheGround) {
  // HFE (and HAA) at base z 0; thigh and shank both 0.16 m at |angle| 0.8 rad from vertical.
  for (const std::string name : {"solo8", "solo9", "solo12"}) {
    const RobotSpec spec = LoadRobotByName(kRobotsDir, name);
    EXPECT_NEAR(spec.default_base_height_m, 0.32 * std::cos(0.8) + 0.017, 1e-4) << name;
  }
}

TEST(RobotDirectoryTest, ListsAndFindsRobots) {
  EXPECT_EQ(ListRobots(kRobotsDir), (std::vector<std::string>{"solo12", "solo8", "solo9"}));
  try {
    LoadRobotByName(kRobotsDir, "solo7");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "no robot \"solo7\" under " + kRobotsDir.string() +
                                         " (robots found: solo12, solo8, solo9)");
  }
}

TEST(RobotDirectoryTest, DefaultRobotsDirHonoursTheEnvironment) {
  const char* old = std::getenv("SOLOBENCH_ROBOTS_DIR");
  const std::string saved = old ? old : "";
  unsetenv("SOLOBENCH_ROBOTS_DIR");
  EXPECT_EQ(fs::weakly_canonical(DefaultRobotsDir()), fs::weakly_canonical(kRobotsDir));
  setenv("SOLOBENCH_ROBOTS_DIR", "/elsewhere/robots", 1);
  EXPECT_EQ(DefaultRobotsDir(), fs::path("/elsewhere/robots"));
  if (old) {
    setenv("SOLOBENCH_ROBOTS_DIR", saved.c_str(), 1);
  } else {
    unsetenv("SOLOBENCH_ROBOTS_DIR");
  }
}

// A two-joint robot written to a fresh temp folder; each test breaks one thing in it.
constexpr const char* kTinyUrdf = R"(<robot name="tiny">
  <!-- <link name="commented_out"/> -->
  <link name="base_link"/>
  <joint name="hip" type="revolute"><parent link="base_link"/><child link="thigh"/></joint>
  <link name="thigh"/>
  <joint name="knee" type="revolute"><parent link="thigh"/><child link="shank"/></joint>
  <link name="shank"/>
  <joint name="ankle" type="fixed"><parent link="shank"/><child link="foot"/></joint>
  <link name="foot"/>
</robot>
)";

constexpr const char* kTinyJson = R"({
  "name": "tiny",
  "urdf": "tiny.urdf",
  "source": "test",
  "joint_order": ["hip", "knee"],
  "actuator_models": {
    "leg": {
      "torque_constant_Nm_per_A": 0.025, "gear_ratio": 9, "max_current_A": 12, "motors": 1,
      "velocity_limit_rad_s": 80, "armature_kg_m2": 3.6e-4, "damping_Nm_s_per_rad": 0,
      "friction_Nm": 0
    }
  },
  "actuators": {"hip": "leg", "knee": "leg"},
  "default_pose_rad": {"hip": 0.8, "knee": -1.6},
  "default_base_height_m": 0.24,
  "standing_pd": {"kp_Nm_per_rad": 20, "kd_Nm_s_per_rad": 0.5},
  "feet": [{"link": "foot", "radius_m": 0.017}],
  "termination_contacts": ["base_link"],
  "variants": {
    "fixed": {"description": "knee welded", "joints": {"knee": {"mode": "locked", "angle_rad": -1}}}
  },
  "assumptions": ["a tiny robot"]
})";

class RobotSpecFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("solobench_robot_spec_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    Write("tiny.urdf", kTinyUrdf);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string File() const { return (dir_ / "robot.json").string(); }

  // The loader's message for `text` as robot.json, or "loaded" when it loads.
  std::string ErrorText(const std::string& text) {
    Write("robot.json", text);
    try {
      LoadRobotSpec(dir_ / "robot.json");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "loaded";
  }
  std::string Error(const Json& j) { return ErrorText(j.dump(2)); }

  static Json Tiny() { return Json::parse(kTinyJson); }

  fs::path dir_;
};

TEST_F(RobotSpecFileTest, TinyRobotLoads) {
  Write("robot.json", kTinyJson);
  const RobotSpec spec = LoadRobotSpec(dir_ / "robot.json");
  EXPECT_EQ(spec.urdf, dir_ / "tiny.urdf");
  EXPECT_EQ(spec.dir, dir_);
  EXPECT_EQ(spec.joint_order, (std::vector<std::string>{"hip", "knee"}));
  EXPECT_DOUBLE_EQ(spec.actuators.at("knee").gear_ratio, 9);
  EXPECT_DOUBLE_EQ(spec.default_pose_rad.at("knee"), -1.6);
  EXPECT_DOUBLE_EQ(spec.standing_kd_Nm_s_per_rad, 0.5);
  ASSERT_EQ(spec.variants.size(), 2u);
  EXPECT_EQ(spec.variants[1].description, "knee welded");
  EXPECT_DOUBLE_EQ(spec.variants[1].joints.at("knee").locked_angle_rad, -1);
}

// termination_contacts: one array is the "base" set; an object names several, "base" among them.
TEST_F(RobotSpecFileTest, TerminationContactSets) {
  Write("robot.json", kTinyJson);
  const RobotSpec single = LoadRobotSpec(dir_ / "robot.json");
  EXPECT_EQ(single.termination_contact_sets.at("base"), (std::vector<std::string>{"base_link"}));

  Json j = Tiny();
  j["termination_contacts"] = {{"base", {"base_link"}}, {"base_and_foot", {"base_link", "foot"}}};
  Write("robot.json", j.dump());
  const RobotSpec named = LoadRobotSpec(dir_ / "robot.json");
  EXPECT_EQ(named.termination_contact_sets.size(), 2u);
  EXPECT_EQ(named.termination_contact_sets.at("base_and_foot"),
            (std::vector<std::string>{"base_link", "foot"}));

  j["termination_contacts"] = {{"legs", {"foot"}}};
  EXPECT_EQ(Error(j), File() +
                          ": /termination_contacts: expected an array of links, or an object of "
                          "named arrays with a \"base\" set, got an object");
  j["termination_contacts"] = {{"base", {"base_link"}}, {"Legs", {"foot"}}};
  EXPECT_EQ(Error(j), File() +
                          ": /termination_contacts/Legs: expected a set name of lowercase "
                          "letters, digits and '_', got string \"Legs\"");
  j["termination_contacts"] = {{"base", {"base_link"}}, {"legs", {"shin"}}};
  EXPECT_EQ(Error(j), File() +
                          ": /termination_contacts/legs/0: expected a link of tiny.urdf, got "
                          "string \"shin\"");
}

TEST_F(RobotSpecFileTest, UnknownKey) {
  Json j = Tiny();
  j["standing_pd"]["kv"] = 1;
  EXPECT_EQ(Error(j), File() +
                          ": /standing_pd/kv: expected one of the keys kp_Nm_per_rad, "
                          "kd_Nm_s_per_rad, got unknown key \"kv\"");
}

TEST_F(RobotSpecFileTest, MissingKey) {
  Json j = Tiny();
  j["actuator_models"]["leg"].erase("max_current_A");
  EXPECT_EQ(Error(j), File() +
                          ": /actuator_models/leg/max_current_A: expected number > 0, "
                          "got missing key");
}

TEST_F(RobotSpecFileTest, WrongType) {
  Json j = Tiny();
  j["default_base_height_m"] = "0.24";
  EXPECT_EQ(Error(j),
            File() + ": /default_base_height_m: expected number > 0, got string \"0.24\"");
}

TEST_F(RobotSpecFileTest, OutOfRange) {
  Json j = Tiny();
  j["actuator_models"]["leg"]["gear_ratio"] = -9;
  EXPECT_EQ(Error(j), File() + ": /actuator_models/leg/gear_ratio: expected number > 0, got -9");
  j = Tiny();
  j["actuator_models"]["leg"]["motors"] = 0;
  EXPECT_EQ(Error(j), File() + ": /actuator_models/leg/motors: expected integer >= 1, got 0");
  j = Tiny();
  j["feet"][0]["radius_m"] = -0.017;
  EXPECT_EQ(Error(j), File() + ": /feet/0/radius_m: expected number > 0, got -0.017");
}

TEST_F(RobotSpecFileTest, UnknownModeListsTheAllowedModes) {
  Json j = Tiny();
  j["variants"]["fixed"]["joints"]["knee"]["mode"] = "welded";
  EXPECT_EQ(Error(j), File() +
                          ": /variants/fixed/joints/knee/mode: expected one of \"actuated\", "
                          "\"locked\", \"passive\", got string \"welded\"");
}

TEST_F(RobotSpecFileTest, JointNotInJointOrder) {
  Json j = Tiny();
  j["default_pose_rad"]["elbow"] = 0;
  EXPECT_EQ(Error(j), File() +
                          ": /default_pose_rad/elbow: expected a joint of joint_order "
                          "(hip, knee), got \"elbow\"");
}

TEST_F(RobotSpecFileTest, JointOrderEntryWithoutActuatorOrPose) {
  Json j = Tiny();
  j["actuators"].erase("knee");
  j["default_pose_rad"].erase("hip");
  EXPECT_EQ(Error(j), File() +
                          ": /actuators/knee: expected an actuator model name, got missing key\n" +
                          File() + ": /default_pose_rad/hip: expected number, got missing key");
}

TEST_F(RobotSpecFileTest, DuplicateJointAndUnknownModel) {
  Json j = Tiny();
  j["joint_order"].push_back("hip");
  j["actuators"]["knee"] = "arm";
  EXPECT_EQ(Error(j),
            File() +
                ": /joint_order/2: expected a joint name not listed before, got duplicate "
                "\"hip\"\n" +
                File() +
                ": /actuators/knee: expected one of the actuator_models \"leg\", "
                "got string \"arm\"");
}

TEST_F(RobotSpecFileTest, NamesMustExistInTheUrdf) {
  Json j = Tiny();
  j["joint_order"] = {"hip", "ankle"};
  j["actuators"] = {{"hip", "leg"}, {"ankle", "leg"}};
  j["default_pose_rad"] = {{"hip", 0}, {"ankle", 0}};
  j["variants"] = Json::object();
  j["feet"][0]["link"] = "commented_out";
  EXPECT_EQ(Error(j), File() +
                          ": /joint_order/1: expected a movable joint of tiny.urdf, got "
                          "fixed joint \"ankle\"\n" +
                          File() +
                          ": /feet/0/link: expected a link of tiny.urdf, got string "
                          "\"commented_out\"");
}

TEST_F(RobotSpecFileTest, MissingUrdf) {
  Json j = Tiny();
  j["urdf"] = "gone.urdf";
  EXPECT_EQ(Error(j), File() +
                          ": /urdf: expected an existing URDF file, got string \"gone.urdf\""
                          " (no file " +
                          (dir_ / "gone.urdf").string() + ")");
}

TEST_F(RobotSpecFileTest, UnreadableFile) {
  try {
    LoadRobotSpec(dir_ / "absent.json");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir_ / "absent.json").string() + ": expected a readable file, got no such file");
  }
  try {
    LoadRobotSpec(dir_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": expected a readable file, got a directory");
  }
}

TEST_F(RobotSpecFileTest, InvalidJsonNamesThePosition) {
  EXPECT_EQ(ErrorText("{\n  \"name\": }"),
            File() +
                ": expected valid JSON, got parse error at line 2, column 11: syntax error "
                "while parsing value - unexpected '}'; expected '[', '{', or a literal");
}

TEST_F(RobotSpecFileTest, DuplicateJsonKey) {
  std::string text = kTinyJson;
  text.replace(text.find("\"hip\": 0.8"), 10, "\"hip\": 0.8, \"hip\": 0.7");
  text.replace(text.find("\"radius_m\""), 10, "\"link\": \"foot\", \"radius_m\"");
  EXPECT_EQ(ErrorText(text),
            File() +
                ": /default_pose_rad/hip: expected each key once per object, got a "
                "duplicate key\n" +
                File() + ": /feet/0/link: expected each key once per object, got a duplicate key");
}

TEST_F(RobotSpecFileTest, NotAnObject) {
  EXPECT_EQ(ErrorText("[1, 2]"),
            File() + ": expected a JSON object at the top level, got an array");
}

TEST_F(RobotSpecFileTest, AngleOnlyWithLockedMode) {
  Json j = Tiny();
  j["variants"]["fixed"]["joints"]["knee"].erase("angle_rad");
  EXPECT_EQ(Error(j), File() +
                          ": /variants/fixed/joints/knee/angle_rad: expected number "
                          "(required with mode \"locked\"), got missing key");
  j = Tiny();
  j["variants"]["fixed"]["joints"]["knee"]["mode"] = "passive";
  EXPECT_EQ(Error(j), File() +
                          ": /variants/fixed/joints/knee/angle_rad: expected no angle_rad "
                          "unless mode is \"locked\", got -1");
}

// A variant's name becomes part of file names (renders, trajectories): no path in it.
TEST_F(RobotSpecFileTest, VariantNamesAreFileSafe) {
  for (const std::string bad : {"../../x", "a/b", ".hidden", "-rf", "tab\tname", ""}) {
    Json j = Tiny();
    j["variants"][bad] = j["variants"]["fixed"];
    j["variants"].erase("fixed");
    EXPECT_EQ(Error(j), File() + ": " + solobench::core::Pointer("/variants", bad) +
                            ": expected a variant name of letters, digits and _ . - (not "
                            "starting with . or -), got " +
                            solobench::core::Describe(Json(bad)));
  }
}

// Errors come in the order of the file, not of the schema: here variants precede the models.
TEST_F(RobotSpecFileTest, TwoErrorsInFileOrder) {
  const Json tiny = Tiny();
  Json j = {{"variants", tiny["variants"]}};
  for (const auto& [key, value] : tiny.items()) j[key] = value;
  j["variants"]["fixed"]["joints"]["knee"]["mode"] = "welded";
  j["actuator_models"]["leg"]["gear_ratio"] = 0;
  EXPECT_EQ(Error(j), File() +
                          ": /variants/fixed/joints/knee/mode: expected one of \"actuated\", "
                          "\"locked\", \"passive\", got string \"welded\"\n" +
                          File() + ": /actuator_models/leg/gear_ratio: expected number > 0, got 0");
}

}  // namespace
}  // namespace solobench::robots

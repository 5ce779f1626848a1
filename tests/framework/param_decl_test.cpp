// Declaring parameters by named properties, and the names a registered type may not repeat.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "components/msgs/scalar.h"
#include "framework/core/registry.h"
#include "framework/core/testing.h"

namespace cohort {
namespace {

enum class Shape { Disc, Box };

// One parameter of each kind, every property named.
class Declared : public Component {
 public:
  explicit Declared(Builder& b) {
    gain = b.real("gain").unit("m/s").range(0, 5).doc("a real").def(1.5);
    count = b.integer("count").range(1, 10).doc("an integer").required();
    verbose = b.flag("verbose").doc("a flag").def(true);
    area = b.reals("area").unit("m").range(-10, 10).doc("a list").def({-6, -4, 6, 4});
    poses = b.table("poses").columns(3).unit("m, m, rad").range(-100, 100).doc("a table").def(Table{});
    shape = b.choice<Shape>("shape")
                .option("disc", Shape::Disc)
                .option("box", Shape::Box)
                .doc("a choice")
                .def(Shape::Box);
  }
  void step(Context&) const override {}

  double gain = 0;
  std::int64_t count = 0;
  bool verbose = false;
  std::vector<double> area;
  Table poses;
  Shape shape = Shape::Disc;
};

const Declared& declared(const Harness& h) {
  return static_cast<const Declared&>(h.component());
}

// What registering a type with this constructor throws; "" when it registers.
template <class T>
std::string registration_error(const std::string& type) {
  Registry r;
  try {
    r.add<T>(type, "test");
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(ParamDecl, SchemaHoldsEveryNamedProperty) {
  Registry r;
  r.add<Declared>("declared", "test");
  const ComponentSchema& s = r.schema("declared");
  ASSERT_EQ(s.params.size(), 6u);

  const ParamSpec& gain = *s.param("gain");
  EXPECT_EQ(gain.kind, ParamKind::Real);
  EXPECT_EQ(gain.unit, "m/s");
  EXPECT_EQ(gain.doc, "a real");
  EXPECT_EQ(gain.min, 0);
  EXPECT_EQ(gain.max, 5);
  EXPECT_EQ(to_text(*gain.def), "1.5");

  const ParamSpec& count = *s.param("count");
  EXPECT_EQ(count.kind, ParamKind::Int);
  EXPECT_TRUE(count.required());
  EXPECT_EQ(count.range_text(), "[1, 10]");
  EXPECT_EQ(count.unit, "");

  EXPECT_EQ(s.param("verbose")->kind, ParamKind::Bool);
  EXPECT_EQ(to_text(*s.param("verbose")->def), "true");
  EXPECT_EQ(to_text(*s.param("area")->def), "[-6, -4, 6, 4]");
  EXPECT_EQ(s.param("area")->kind, ParamKind::RealList);

  const ParamSpec& poses = *s.param("poses");
  EXPECT_EQ(poses.kind, ParamKind::Table);
  EXPECT_EQ(poses.row_size, 3);
  EXPECT_EQ(poses.unit, "m, m, rad");

  const ParamSpec& shape = *s.param("shape");
  EXPECT_EQ(shape.kind, ParamKind::String);
  EXPECT_EQ(shape.choices, (std::vector<std::string>{"disc", "box"}));
  EXPECT_EQ(to_text(*shape.def), "\"box\"");
  EXPECT_EQ(shape.range_text(), "one of: disc, box");
  EXPECT_EQ(shape.check(std::string("cube")),
            "parameter 'shape' = 'cube' is not allowed; expected one of: disc, box");
}

TEST(ParamDecl, LeavesOutWhatIsNotNamed) {
  struct Bare : Component {
    explicit Bare(Builder& b) { b.real("x").doc("unbounded, dimensionless").def(0.0); }
    void step(Context&) const override {}
  };
  Registry r;
  r.add<Bare>("bare", "test");
  const ParamSpec& x = r.schema("bare").params.at(0);
  EXPECT_EQ(x.unit, "");
  EXPECT_EQ(x.range_text(), "");
  EXPECT_TRUE(std::isinf(x.min) && std::isinf(x.max));
}

TEST(ParamDecl, ReturnsTheDefaultsWhenTheGraphSetsNothing) {
  Harness h = Harness::of<Declared>({{"count", std::int64_t{3}}});
  const Declared& d = declared(h);
  EXPECT_EQ(d.gain, 1.5);
  EXPECT_EQ(d.count, 3);
  EXPECT_TRUE(d.verbose);
  EXPECT_EQ(d.area, (std::vector<double>{-6, -4, 6, 4}));
  EXPECT_TRUE(d.poses.empty());
  EXPECT_EQ(d.shape, Shape::Box);
}

TEST(ParamDecl, ReturnsTheGraphsValues) {
  Harness h = Harness::of<Declared>({{"gain", std::int64_t{2}},  // an integer given to a real
                                     {"count", std::int64_t{4}},
                                     {"verbose", false},
                                     {"area", std::vector<double>{1, 2}},
                                     {"poses", Table{{1, 2, 3}}},
                                     {"shape", std::string("disc")}});
  const Declared& d = declared(h);
  EXPECT_EQ(d.gain, 2.0);
  EXPECT_EQ(d.count, 4);
  EXPECT_FALSE(d.verbose);
  EXPECT_EQ(d.area, (std::vector<double>{1, 2}));
  EXPECT_EQ(d.poses, (Table{{1, 2, 3}}));
  EXPECT_EQ(d.shape, Shape::Disc);
}

TEST(ParamDecl, RequiredReadsTheAllowedValueNearestZeroWhileOnlyTheSchemaIsRead) {
  Builder b("declared");
  const Declared d(b);
  EXPECT_EQ(d.count, 1);
  EXPECT_TRUE(b.schema().param("count")->required());
}

TEST(ParamDecl, RequiredChoiceReadsItsFirstOptionWhileOnlyTheSchemaIsRead) {
  struct Picky : Component {
    explicit Picky(Builder& b)
        : shape(b.choice<Shape>("shape")
                    .option("box", Shape::Box)
                    .option("disc", Shape::Disc)
                    .doc("x")
                    .required()) {}
    void step(Context&) const override {}
    Shape shape;
  };
  Builder b("picky");
  EXPECT_EQ(Picky(b).shape, Shape::Box);
  EXPECT_TRUE(b.schema().param("shape")->required());
  EXPECT_EQ(static_cast<const Picky&>(Harness::of<Picky>({{"shape", std::string("disc")}}).component()).shape,
            Shape::Disc);
}

TEST(ParamDecl, AChoiceWhoseDefaultIsNoneOfItsOptionsIsRejectedAtRegistration) {
  struct BadDefault : Component {
    explicit BadDefault(Builder& b) {
      b.choice<Shape>("shape").option("disc", Shape::Disc).doc("x").def(Shape::Box);
    }
    void step(Context&) const override {}
  };
  EXPECT_EQ(registration_error<BadDefault>("bad_default"),
            "component type 'bad_default': parameter 'shape': its default is none of its options");
}

TEST(ParamDecl, AChoiceListingAnOptionTwiceIsRejectedAtRegistration) {
  struct Twice : Component {
    explicit Twice(Builder& b) {
      b.choice<Shape>("shape")
          .option("disc", Shape::Disc)
          .option("disc", Shape::Box)
          .doc("x")
          .def(Shape::Disc);
    }
    void step(Context&) const override {}
  };
  EXPECT_EQ(registration_error<Twice>("twice"),
            "component type 'twice': parameter 'shape' lists option 'disc' twice");
}

TEST(ParamDecl, AChoiceWithoutOptionsIsRejectedAtRegistration) {
  struct Empty : Component {
    explicit Empty(Builder& b) { b.choice<Shape>("shape").doc("x").required(); }
    void step(Context&) const override {}
  };
  EXPECT_EQ(registration_error<Empty>("empty"), "component type 'empty': parameter 'shape' has no options");
}

struct TwinInputs : Component {
  explicit TwinInputs(Builder& b) {
    b.input<msgs::Scalar>("in", "one");
    b.input<msgs::Scalar>("in", "the other");
  }
  void step(Context&) const override {}
};
struct TwinOutputs : Component {
  explicit TwinOutputs(Builder& b) {
    b.output<msgs::Scalar>("out", "one");
    b.output<msgs::Scalar>("out", "the other");
  }
  void step(Context&) const override {}
};
struct TwinParams : Component {
  explicit TwinParams(Builder& b) {
    b.real("k").doc("a real").def(1.0);
    b.integer("k").doc("an integer of the same name").def(1);
  }
  void step(Context&) const override {}
};

TEST(Registry, RejectsATypeDeclaringAnInputTwice) {
  EXPECT_EQ(registration_error<TwinInputs>("twin_inputs"),
            "component type 'twin_inputs' declares input 'in' twice");
}

TEST(Registry, RejectsATypeDeclaringAnOutputTwice) {
  EXPECT_EQ(registration_error<TwinOutputs>("twin_outputs"),
            "component type 'twin_outputs' declares output 'out' twice");
}

TEST(Registry, RejectsATypeDeclaringAParameterTwice) {
  EXPECT_EQ(registration_error<TwinParams>("twin_params"),
            "component type 'twin_params' declares parameter 'k' twice");
}

TEST(Registry, LeavesTheRegistryWithoutTheRejectedType) {
  Registry r;
  EXPECT_THROW(r.add<TwinParams>("twin_params", "test"), std::logic_error);
  EXPECT_FALSE(r.has("twin_params"));
}

// A connection names an output after `from:` and an input after `to:`, so a relay may name both
// after the channel it passes on.
TEST(Registry, AcceptsAnInputAndAnOutputOfTheSameName) {
  struct Relay : Component {
    explicit Relay(Builder& b) {
      b.input<msgs::Scalar>("signal", "in");
      b.output<msgs::Scalar>("signal", "out");
    }
    void step(Context&) const override {}
  };
  EXPECT_EQ(registration_error<Relay>("relay"), "");
}

TEST(Registry, ReadsTheSchemaWhenATypeIsRegistered) {
  int built = 0;
  Registry r;
  r.add("counted", "test", [&built](Builder& b) {
    ++built;
    return std::make_unique<Declared>(b);
  });
  EXPECT_EQ(built, 1);
  EXPECT_EQ(r.schema("counted").params.size(), 6u);
  EXPECT_EQ(built, 1) << "schema() reads what registration stored";
}

TEST(Harness, RejectsATypeDeclaringANameTwice) {
  EXPECT_THROW(Harness::of<TwinInputs>(), std::logic_error);
  EXPECT_THROW(Harness::of<TwinParams>(), std::logic_error);
}

}  // namespace
}  // namespace cohort

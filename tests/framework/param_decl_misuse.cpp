// Parameter declarations that must not compile, one per CASE (1, 2, ...); without CASE, or with
// CASE=0, the same kinds declared rightly, which must compile. param_decl_misuse_check.sh
// compiles each case and checks that the compiler's error is the expected one.
#include "framework/core/component.h"

#ifndef CASE
#define CASE 0
#endif

namespace cohort {

enum class Mode { A, B };

struct Misuse : Component {
  explicit Misuse(Builder& b) {
#if CASE == 1  // the positional form, where a swapped unit and doc compiled
    b.real("k", 1.0, "gain", 0, 1, "m");
#elif CASE == 2  // an integer parameter with a real default
    b.integer("n").doc("count").def(1.5);
#elif CASE == 3  // a flag with an integer default
    b.flag("f").doc("switch").def(1);
#elif CASE == 4  // a real parameter with a bool default
    b.real("k").doc("gain").def(true);
#elif CASE == 5  // a choice with a default that is not one of its values
    b.choice<Mode>("m").option("a", Mode::A).doc("mode").def("a");
#elif CASE == 6  // a declaration without def() or required(): declares nothing
    b.real("k").unit("m").doc("gain");
#elif CASE == 7  // an integer parameter with a real range
    b.integer("n").range(0.5, 2.0).doc("count").def(1);
#elif CASE == 8  // a unit on a flag
    b.flag("f").unit("m").doc("switch").def(true);
#else
    b.real("k").unit("m").range(0, 1).doc("gain").def(1);
    b.integer("n").range(0, 10).doc("count").def(1);
    b.flag("f").doc("switch").def(true);
    b.reals("l").unit("m").range(0, 1).doc("list").def({0, 1});
    b.table("t").columns(2).doc("rows").required();
    b.choice<Mode>("m").option("a", Mode::A).option("b", Mode::B).doc("mode").def(Mode::B);
#endif
  }
  void step(Context&) const override {}
};

}  // namespace cohort

// Every kind of bad graph file gives an error naming file:line:column and saying what was
// expected; several errors in one file are all reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "framework/graph/loader.h"
#include "tests/framework/test_components.h"

using namespace cohort;

namespace {

struct Expect {
  std::string where;    ///< "file:line:column", relative to tests/graphs/bad/
  std::string message;  ///< a part of the message
};
struct Case {
  std::string file;
  std::vector<Expect> errors;  ///< exactly these, in this order
};

const std::string kDir = std::string(COHORT_SOURCE_DIR) + "/tests/graphs/bad/";

std::vector<Case> cases() {
  return {
      {"bad_yaml_syntax.yaml", {{"bad_yaml_syntax.yaml:2:11", "invalid YAML: end of map flow not found"}}},
      {"not_a_mapping.yaml",
       {{"not_a_mapping.yaml:1:1", "must be a mapping of clock, components, connections; found a list"}}},
      {"empty.yaml", {{"empty.yaml:1:1", "the graph file is empty"}}},
      {"unknown_top_key.yaml",
       {{"unknown_top_key.yaml:3:1", "unknown key 'conections'; expected one of: clock"}}},
      {"duplicate_key.yaml", {{"duplicate_key.yaml:4:26", "duplicate key 'value' (first at"}}},
      {"unknown_type.yaml",
       {{"unknown_type.yaml:3:11", "unknown component type 'integrater' (did you mean 'integrator'?)"}}},
      {"unknown_output_port.yaml",
       {{"unknown_output_port.yaml:5:12", "'src' (constant) has no output 'output'; its outputs: out"}}},
      {"unknown_input_port.yaml",
       {{"unknown_input_port.yaml:6:25", "'g' (gain) has no input 'input'; its inputs: in"}}},
      {"unknown_component_in_connection.yaml",
       {{"unknown_component_in_connection.yaml:6:12", "no component named 'sorc' (did you mean 'src'?)"}}},
      {"type_mismatch.yaml",
       {{"type_mismatch.yaml:6:9",
         "type mismatch: w.pose carries cohort::msgs::Pose2 but g.in takes cohort::msgs::Scalar"}}},
      {"missing_required_param.yaml",
       {{"missing_required_param.yaml:2:5",
         "component 'w' (widget) needs parameter 'count' (int, [1, 10])"}}},
      {"mistyped_param_real.yaml",
       {{"mistyped_param_real.yaml:6:14", "parameter 'speed' expects a real number, got 'fast'"}}},
      {"mistyped_param_int.yaml",
       {{"mistyped_param_int.yaml:5:14", "parameter 'count' expects an integer, got '2.5'"}}},
      {"mistyped_param_quoted_number.yaml",
       {{"mistyped_param_quoted_number.yaml:4:31", "expects a real number, got the string \"1.5\""}}},
      {"out_of_range_param.yaml",
       {{"out_of_range_param.yaml:6:14", "parameter 'speed' = 7.5 is out of range; allowed [0, 5] m/s"}}},
      {"bad_choice.yaml",
       {{"bad_choice.yaml:4:30", "parameter 'mode' = 'medium' is not allowed; expected one of: fast, slow"}}},
      {"table_row_size.yaml",
       {{"table_row_size.yaml:6:14", "parameter 'poses' row 1 has 2 values; expected 3"}}},
      {"table_not_numbers.yaml",
       {{"table_not_numbers.yaml:6:19", "expects real numbers in its rows, got 'zero'"}}},
      {"unknown_param.yaml",
       {{"unknown_param.yaml:6:7", "unknown parameter 'sped' for widget (did you mean 'speed'?)"}}},
      {"component_problem.yaml",
       {{"component_problem.yaml:6:14", "parameter 'poses': has 1 rows but count is 3"}}},
      {"duplicate_names.yaml", {{"duplicate_names.yaml:4:12", "duplicate component name 'src' (first at"}}},
      {"unconnected_required_input.yaml",
       {{"unconnected_required_input.yaml:3:5",
         "required input 'g.in' (cohort::msgs::Scalar) is not connected"}}},
      {"rate_not_dividing.yaml",
       {{"rate_not_dividing.yaml:3:39",
         "period of 3.33333 ms, which is not a whole multiple of the clock step 1 ms"}}},
      {"rate_faster_than_clock.yaml",
       {{"rate_faster_than_clock.yaml:3:39", "is faster than the clock allows"}}},
      {"rate_not_a_number.yaml",
       {{"rate_not_a_number.yaml:2:39", "rate must be a positive frequency in Hz, got 'fast'"}}},
      {"bad_process_name.yaml",
       {{"bad_process_name.yaml:2:42",
         "process name 'robot-1' must be an identifier: a letter or '_', then letters, digits or '_'"}}},
      {"algebraic_loop.yaml", {{"algebraic_loop.yaml:6:5", "algebraic loop: a -> b -> c -> a"}}},
      {"self_loop.yaml", {{"self_loop.yaml:4:5", "algebraic loop: s -> s"}}},
      {"double_connection.yaml",
       {{"double_connection.yaml:7:23", "input g.in takes one connection and is already connected at"}}},
      {"bad_connection_syntax.yaml",
       {{"bad_connection_syntax.yaml:5:12", "expected component.output, got 'a'"}}},
      {"include_missing_file.yaml", {{"include_missing_file.yaml:2:11", "cannot read graph file"}}},
      {"include_missing_arg.yaml", {{"include_missing_arg.yaml:2:11", "needs argument 'id'"}}},
      {"include_unknown_arg.yaml",
       {{"include_unknown_arg.yaml:3:25", "takes no argument 'gian'; it takes: id, gain"}}},
      {"undefined_substitution.yaml",
       {{"undefined_substitution.yaml:4:39", "unknown argument '${kk}'; arguments here: k"}}},
      {"include_cycle.yaml", {{"include_cycle_b.yaml:2:11", "include cycle"}}},
      {"clock_bad_step.yaml",
       {{"clock_bad_step.yaml:3:9", "clock.step must be a time in seconds in (0, 10], got '-0.001'"}}},
      {"clock_bad_mode.yaml",
       {{"clock_bad_mode.yaml:1:15", "clock.mode must be 'simulated' or 'wall', got 'fast'"}}},
      {"clock_in_included_file.yaml",
       {{"with_clock.inc.yaml:1:8", "'clock' may only be set in the top-level graph file"}}},
      {"plugins_in_included_file.yaml",
       {{"with_plugins.inc.yaml:1:10", "'plugins' may only be set in the top-level graph file"}}},
      {"plugins_not_a_list.yaml",
       {{"plugins_not_a_list.yaml:1:10", "'plugins' must be a list of component libraries; found a scalar"}}},
      {"plugins_without_loader.yaml",
       {{"plugins_without_loader.yaml:1:11",
         "this program does not load component libraries (the cohort binary does)"},
        {"plugins_without_loader.yaml:1:23",
         "a 'plugins' entry is the path or name of a component library"}}},
      {"external_without_provider.yaml",
       {{"external_without_provider.yaml:3:1",
         "this graph reads external channels (src.out) and runs only where something provides them, such as "
         "a recording: cohort replay FILE "
         "--graph "}}},
      {"external_bad_entry.yaml",
       {{"external_bad_entry.yaml:1:21", "expected an external channel component.port, got 'noport'"},
        {"external_bad_entry.yaml:1:1",
         "this graph reads external channels (src.out) and runs only where something provides them"}}},
      {"bad_qos.yaml",
       {{"bad_qos.yaml:6:34",
         "qos expects a kind of delivery, one of: state, reliable_state, latched, event; got 'reliable'"},
        {"bad_qos.yaml:7:34",
         "qos expects a kind of delivery, one of: state, reliable_state, latched, event; got a "}}},
      {"for_each_not_a_list.yaml",
       {{"for_each_not_a_list.yaml:4:15",
         "'for_each' repeats the include over a list, like ${robots}; got a scalar '3' (written at "}}},
      {"for_each_unknown_variable.yaml",
       {{"for_each_unknown_variable.yaml:5:16", "unknown argument '${j}'; arguments here: i"}}},
      {"for_each_past_the_end.yaml",
       {{"for_each_past_the_end.yaml:5:33", "'m' has 2 items, so '[2]' is past its end"}}},
      {"for_each_without_as.yaml", {{"for_each_without_as.yaml:3:15", "'for_each' needs 'as: NAME'"}}},
      {"for_each_duplicate_name.yaml",
       {{"for_each_duplicate_name.yaml:3:22", "this 'for_each' item makes a component 'src_1' ("}}},
      {"for_each_hides_argument.yaml",
       {{"for_each_hides_argument.yaml:5:9", "'as: id' would hide the argument 'id' of this file"}}},
      {"as_without_for_each.yaml",
       {{"as_without_for_each.yaml:3:9", "'as' names the item of a 'for_each' list; this include has no"}}},
      {"pattern_matches_nothing.yaml",
       {{"pattern_matches_nothing.yaml:5:12",
         "the pattern 'g_*.out' matches no output of the graph's components (no component is named like "
         "'g_*')"},
        {"pattern_matches_nothing.yaml:6:12", "(named like it, without an output 'in': src_1)"}}},
      {"pattern_bad_except.yaml",
       {{"pattern_bad_except.yaml:6:33",
         "'except' leaves out channels that 'src_*.out' matches (src_1.out, src_2.out); 'src_3.out' is not "
         "one"},
        {"pattern_bad_except.yaml:7:31", "'except' leaves channels out of a pattern 'from'"}}},
      {"pattern_in_to.yaml",
       {{"pattern_in_to.yaml:5:25", "'g_*.in': a pattern ('*') may only be a connection's 'from'"}}},
      {"multiple_errors.yaml",
       {{"multiple_errors.yaml:3:39", "rate 300 Hz of 'src'"},
        {"multiple_errors.yaml:4:45", "parameter 'speed' = 9 is out of range"},
        {"multiple_errors.yaml:4:5", "needs parameter 'count'"},
        {"multiple_errors.yaml:5:21", "unknown component type 'gian' (did you mean 'gain'?)"},
        {"multiple_errors.yaml:8:25", "has no input 'input'"},
        {"multiple_errors.yaml:6:5", "required input 'h.in'"}}},
  };
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.file;
}

class BadGraph : public ::testing::TestWithParam<Case> {};

TEST_P(BadGraph, ReportsWhereAndWhat) {
  const Case& c = GetParam();
  const Registry reg = testing_components::make_registry();
  Diagnostics diag;
  auto spec = load_graph(kDir + c.file, reg, {}, diag);
  EXPECT_FALSE(spec.has_value());
  std::string all;
  for (const auto& d : diag.items()) all += d.str() + "\n";
  ASSERT_EQ(diag.size(), c.errors.size()) << all;
  for (std::size_t i = 0; i < c.errors.size(); ++i) {
    const Diagnostic& d = diag.items()[i];
    const std::string where = d.loc.str();
    const std::string want = kDir + c.errors[i].where;
    EXPECT_EQ(where, want) << all;
    EXPECT_NE(d.message.find(c.errors[i].message), std::string::npos) << "message: " << d.message;
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadGraph, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string n = info.param.file.substr(0, info.param.file.find('.'));
  for (char& ch : n)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

TEST(BadGraph, EveryFileInTheFolderIsCovered) {
  // A bad graph file added without an expectation would silently test nothing.
  std::set<std::string> covered;
  for (const auto& c : cases()) covered.insert(c.file);
  for (const char* helper : {"include_cycle_b.yaml", "with_clock.inc.yaml", "with_plugins.inc.yaml"})
    covered.insert(helper);
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kDir)) {
    ++n;
    EXPECT_TRUE(covered.count(e.path().filename().string())) << e.path();
  }
  EXPECT_GE(n, 20u);
}

TEST(BadGraph, PluginsAreLoadedBeforeValidationAndTheirErrorsPlacedAtTheEntry) {
  const Registry reg = testing_components::make_registry();
  std::vector<std::pair<std::string, std::string>> asked;
  LoadOptions o;
  o.load_plugin = [&](const std::string& name, const std::string& dir) {
    asked.emplace_back(name, dir);
    return name == "good" ? std::string() : name + ": cannot load component library: no";
  };
  const std::string text =
      "plugins: [good, ./bad.so]\n"
      "components:\n"
      "  - {name: a, type: not_yet_known}\n";
  Diagnostics diag;
  EXPECT_FALSE(load_graph_text(text, "dir/inline.yaml", reg, o, diag));
  ASSERT_EQ(diag.size(), 1u);  // the unknown type would only repeat it
  EXPECT_EQ(diag.items()[0].str(),
            "dir/inline.yaml:1:17: error: ./bad.so: cannot load component library: no");
  const std::vector<std::pair<std::string, std::string>> want = {{"good", "dir"}, {"./bad.so", "dir"}};
  EXPECT_EQ(asked, want);
}

TEST(BadGraph, ExternalChannelsAreCheckedAgainstTheirProvider) {
  const Registry reg = testing_components::make_registry();
  LoadOptions o;
  o.external = ExternalChannels{
      "the recording rec.mcap",
      "`cohort info rec.mcap` lists its channels",
      {{"src.out", "cohort::msgs::Scalar"}, {"w.pose", "cohort::msgs::Pose2"}, {"odd.out", "foo::Unknown"}}};
  const std::string text =
      "external: [src.out, w.pose, odd.out, src.outt, g.out]\n"
      "components:\n"
      "  - {name: g, type: gain}\n"
      "  - {name: h, type: gain}\n"
      "  - {name: k, type: gain}\n"
      "connections:\n"
      "  - {from: src.out, to: g.in}\n"
      "  - {from: w.pose, to: h.in}\n"
      "  - {from: w.pos, to: k.in}\n";
  Diagnostics diag;
  EXPECT_FALSE(load_graph_text(text, "inline.yaml", reg, o, diag));
  std::string all;
  for (const auto& d : diag.items()) all += d.str() + "\n";
  EXPECT_EQ(
      all,
      "inline.yaml:1:29: error: channel 'odd.out' of the recording rec.mcap carries 'foo::Unknown', which no "
      "registered "
      "component reads or writes\n"
      "inline.yaml:1:38: error: the recording rec.mcap has no channel 'src.outt' (did you mean 'src.out'?)\n"
      "inline.yaml:1:48: error: 'g' is a component of this graph; an external channel comes from a producer "
      "the "
      "graph does not declare (connect g.out directly)\n"
      "inline.yaml:8:24: error: type mismatch: w.pose (external) carries cohort::msgs::Pose2 but h.in takes "
      "cohort::msgs::Scalar\n"
      "inline.yaml:9:12: error: no component named 'w' and no external channel 'w.pos' (did you mean "
      "'w.pose'?); a channel provided from outside must be listed under 'external'\n");
  // The good part: src.out feeds g.in through the replay, not through a connection of the schedule.
  Diagnostics ok_diag;
  auto spec = load_graph_text(
      "external: [src.out]\ncomponents:\n  - {name: g, type: gain}\nconnections:\n  - {from: src.out, to: "
      "g.in}\n",
      "ok.yaml", reg, o, ok_diag);
  ASSERT_TRUE(spec) << ok_diag.items().front().str();
  ASSERT_EQ(spec->external.size(), 1u);
  EXPECT_EQ(spec->external[0].topic, "src.out");
  EXPECT_EQ(spec->external[0].type->name, "cohort::msgs::Scalar");
  EXPECT_TRUE(spec->connections.empty());
  ASSERT_EQ(spec->external_connections.size(), 1u);
  EXPECT_EQ(spec->external_connections[0].from_component, "src");
  EXPECT_EQ(spec->external_connections[0].from_port, "out");
  EXPECT_EQ(spec->external_connections[0].to_component, "g");
}

TEST(BadGraph, OverrideErrorsNameTheOverride) {
  const Registry reg = testing_components::make_registry();
  LoadOptions o;
  o.overrides = {"w.speed=9", "nosuch.k=1", "w.count", "w.count=[1"};
  Diagnostics diag;
  const std::string text = "components:\n  - {name: w, type: widget, params: {count: 1}}\n";
  EXPECT_FALSE(load_graph_text(text, "inline.yaml", reg, o, diag));
  ASSERT_EQ(diag.size(), 4u);
  EXPECT_EQ(diag.items()[0].str(), "--set nosuch.k=1: error: no component named 'nosuch'");
  EXPECT_EQ(diag.items()[1].str(),
            "--set w.count: error: expected component.param=value (or clock.key=value)");
  EXPECT_NE(diag.items()[2].str().find("--set w.count=[1"), std::string::npos);
  EXPECT_EQ(diag.items()[3].str(),
            "--set w.speed=9: error: parameter 'speed' = 9 is out of range; allowed [0, 5] m/s");
}

}  // namespace

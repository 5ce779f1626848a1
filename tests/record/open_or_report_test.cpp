// open_or_report: what a command prints when a recording cannot be opened, or opens damaged.
#include <cstdio>

#include "framework/record/open_or_report.h"
#include "tests/record/record_fixture.h"

using namespace cohort;
using namespace cohort::record;
using namespace cohort::record::testing;

namespace {

// What open_or_report (and report_issues) print, and whether it opened.
struct Printed {
  bool opened = false;
  std::string text;
};

std::string read_back(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[512];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  std::fclose(f);
  return s;
}

Printed open_printing(const std::string& path, McapReader& reader) {
  std::FILE* f = std::tmpfile();
  const bool opened = open_or_report(path, reader, "info", f);
  return {opened, read_back(f)};
}

}  // namespace

TEST(OpenOrReport, NamesTheCommandAndWhyAFileCannotBeRead) {
  ScratchDir dir;
  McapReader r;
  Printed p = open_printing(dir.file("missing.mcap"), r);
  EXPECT_FALSE(p.opened);
  EXPECT_EQ(p.text, "cohort info: error: " + dir.file("missing.mcap") + ": no such file\n");
  p = open_printing(dir.file(""), r);
  EXPECT_FALSE(p.opened);
  EXPECT_NE(p.text.find("is a directory, not an MCAP recording"), std::string::npos) << p.text;
  write_bytes(dir.file("empty.mcap"), {});
  p = open_printing(dir.file("empty.mcap"), r);
  EXPECT_FALSE(p.opened);
  EXPECT_NE(p.text.find("cohort info: error: "), std::string::npos) << p.text;
  EXPECT_NE(p.text.find("empty file"), std::string::npos) << p.text;
  write_bytes(dir.file("text.mcap"), {'h', 'e', 'l', 'l', 'o', '\n'});
  p = open_printing(dir.file("text.mcap"), r);
  EXPECT_FALSE(p.opened);
  EXPECT_NE(p.text.find("not an MCAP file"), std::string::npos) << p.text;
}

TEST(OpenOrReport, OpensADamagedRecordingAndWarnsOfEachIssue) {
  ScratchDir dir;
  const std::string path = dir.file("cut.mcap");
  write_recording(path, Compression::Lz4, 200, 1024);
  McapReader whole;
  Printed p = open_printing(path, whole);
  EXPECT_TRUE(p.opened);
  EXPECT_EQ(p.text, "") << "an intact recording opens silently";

  auto bytes = read_bytes(path);
  bytes.resize(bytes.size() / 2);
  write_bytes(path, bytes);
  McapReader r;
  p = open_printing(path, r);
  EXPECT_TRUE(p.opened);
  ASSERT_FALSE(r.issues().empty());
  EXPECT_EQ(p.text, r.issues_text());
  EXPECT_EQ(p.text.rfind("warning: " + path + ": ", 0), 0u) << p.text;

  // report_issues prints from the issue it is given on, as open_or_report printed the first ones.
  std::FILE* f = std::tmpfile();
  report_issues(r, r.issues().size() - 1, f);
  EXPECT_EQ(read_back(f), "warning: " + path + ": " + r.issues().back().text + "\n");
  f = std::tmpfile();
  report_issues(r, r.issues().size(), f);
  EXPECT_EQ(read_back(f), "");
}

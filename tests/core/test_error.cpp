// InputError messages: one line, bounded, the field kept in front and the end of long
// values kept (where a path or a number tells most).
#include "bioaware/core/error.hpp"

#include <gtest/gtest.h>

using namespace bioaware;

TEST(Error, MessagesAreOneBoundedLine) {
  const InputError e("file.csv:3", "column 'x': got " + std::string(100000, 'y') + "\nsecond line");
  const std::string what = e.what();
  EXPECT_LE(what.size(), kMaxErrorMessage + 8);
  EXPECT_EQ(what.rfind("file.csv:3: column 'x': got yyy", 0), 0u) << what;
  EXPECT_EQ(what.find('\n'), std::string::npos);
  EXPECT_EQ(e.field(), "file.csv:3");
  const InputError short_one("a", "b");
  EXPECT_STREQ(short_one.what(), "a: b");
}

TEST(Error, BytesThatAreNoUtf8AreShownAsQuestionMarks) {
  // A binary file quoted in a message: the message stays text (a terminal, a JSON log).
  EXPECT_EQ(boundedText("a\xbd\xff" "b\xC3\xA9" "c\xE2\x82", 50), "a??b\xC3\xA9" "c??");
  const InputError e("img.png:1", std::string("got '\x89PNG\x1a\xbd'"));
  for (char c : std::string(e.what())) EXPECT_NE(static_cast<unsigned char>(c), 0xbd);
}

TEST(Error, LongValuesAreElidedInTheMiddle) {
  const std::string path = "/very/" + std::string(300, 'd') + "/end_of_the_path.yaml";
  const std::string shown = showValue(path);
  EXPECT_LE(shown.size(), 96u + 8);
  EXPECT_NE(shown.find("end_of_the_path.yaml'"), std::string::npos) << shown;
  EXPECT_EQ(shown.rfind("'/very/", 0), 0u) << shown;
  EXPECT_EQ(showValue(std::string("abc")), "'abc'");
  EXPECT_EQ(boundedText("a\tb\x01" "c", 50), "a b c");
  // Never cut inside a UTF-8 character.
  std::string accents;
  for (int i = 0; i < 200; ++i) accents += "\xC3\xA9";  // é
  for (std::size_t max : {59u, 60u, 61u, 62u}) {
    const std::string cut = boundedText(accents, max);
    EXPECT_LE(cut.size(), max + 4);
    for (std::size_t i = 0; i < cut.size(); ++i) {
      if (cut[i] == '\xC3') { EXPECT_EQ(cut[i + 1], '\xA9') << "cut inside a character at " << i; }
      if (cut[i] == '\xA9') { EXPECT_TRUE(i > 0 && (cut[i - 1] == '\xC3')) << "stray continuation byte at " << i; }
    }
  }
}

TEST(InputError, TheFirstByteThatIsNotUtf8) {
  using bioaware::firstInvalidUtf8;
  EXPECT_EQ(firstInvalidUtf8(""), std::string::npos);
  EXPECT_EQ(firstInvalidUtf8("plain \xC3\xA9t\xC3\xA9 \xE2\x80\xA6 \xF0\x9F\x96\x90"), std::string::npos);
  EXPECT_EQ(firstInvalidUtf8("ab\xA0"), 2u);          // a continuation byte with no lead
  EXPECT_EQ(firstInvalidUtf8("ab\xF3\xA0\xA0"), 2u);  // a 4-byte lead cut short by the end
  EXPECT_EQ(firstInvalidUtf8("\xC3(x"), 0u);          // a lead followed by no continuation
}

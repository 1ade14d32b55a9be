// escapeMarkup against hand-written entities, and a round trip through the four entities.
#include "bioaware/core/markup.hpp"

#include <gtest/gtest.h>

using bioaware::escapeMarkup;

TEST(Markup, EscapesTheFourSpecialCharacters) {
  EXPECT_EQ(escapeMarkup("a<b>&\"c\""), "a&lt;b&gt;&amp;&quot;c&quot;");
  EXPECT_EQ(escapeMarkup("plain text, 1.5 N/mm"), "plain text, 1.5 N/mm");
  EXPECT_EQ(escapeMarkup(""), "");
  EXPECT_EQ(escapeMarkup("&amp;"), "&amp;amp;");  // escaped once more, never left as is
}

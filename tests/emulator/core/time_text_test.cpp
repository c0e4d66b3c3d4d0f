// Times as text from integer Ticks (emulator/core/time_text.h): exact strings, the rounding
// rule at its ties, and agreement with the printf("%.3f", ns / 1e6) it replaced.
#include "emulator/core/time_text.h"

#include <cstdint>
#include <cstdio>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace {

using emu::Rounding;

std::string printf_ms(emu::Ticks ns) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", static_cast<double>(ns) / 1e6);
    return text;
}

TEST(TimeText, MillisecondsToTheMicrosecond) {
    EXPECT_EQ(emu::ms_text(0), "0.000");
    EXPECT_EQ(emu::ms_text(1), "0.000");
    EXPECT_EQ(emu::ms_text(60'000'000), "60.000");
    EXPECT_EQ(emu::ms_text(12'345'678), "12.346");
    EXPECT_EQ(emu::ms_text(41'666'666), "41.667");
    EXPECT_EQ(emu::ms_text(115'000'000'000'000), "115000000.000");
}

TEST(TimeText, TiesGoTheWayTheDoubleLies) {
    // Exactly half a microsecond: up when the double nearest the value is above it, down when
    // below. The main job prints all of these (its loads, deck-loader times, frame times).
    EXPECT_EQ(emu::ms_text(414'500), "0.414"); // 0.41449999...
    EXPECT_EQ(emu::ms_text(444'500), "0.445"); // 0.44450000...1
    EXPECT_EQ(emu::ms_text(5'301'500), "5.301");
    EXPECT_EQ(emu::ms_text(71'506'500), "71.507");
    EXPECT_EQ(emu::ms_text(27'094'698'500), "27094.698");
    EXPECT_EQ(emu::ms_text(1'234'500), "1.234");
    EXPECT_EQ(emu::ms_text(2'675'500), "2.675");
    EXPECT_EQ(emu::ms_text(500), "0.001");
    EXPECT_EQ(emu::ms_text(1'500), "0.002");
    EXPECT_EQ(emu::ms_text(2'500), "0.003");
    EXPECT_EQ(emu::ms_text(999'999'500), "1000.000");
    EXPECT_EQ(emu::ms_text(499), "0.000");
    EXPECT_EQ(emu::ms_text(501), "0.001");
    // A double exactly on the tie goes to the even digit.
    EXPECT_EQ(emu::ms_text(62'500), "0.062");
    EXPECT_EQ(emu::ms_text(187'500), "0.188");
    EXPECT_EQ(emu::ms_text(1'250'000, 1), "1.2");
    EXPECT_EQ(emu::ms_text(1'750'000, 1), "1.8");
    EXPECT_EQ(emu::ms_text(1'350'000, 1), "1.4");
    EXPECT_EQ(emu::ms_text(1'450'000, 1), "1.4");
}

TEST(TimeText, AgreesWithTheDoubleItReplacedOnEveryTie) {
    // Every tie in ranges of small, middling and large times, and every other remainder.
    for (const emu::Ticks base : {emu::Ticks{0}, emu::Ticks{41'666'000}, emu::Ticks{9'876'543'000},
                                  emu::Ticks{27'094'000'000'000}}) {
        for (emu::Ticks ns = base + 500; ns < base + 2'000'000; ns += 1'000) {
            ASSERT_EQ(emu::ms_text(ns), printf_ms(ns)) << ns;
        }
        for (emu::Ticks ns = base; ns < base + 20'000; ns += 7) {
            ASSERT_EQ(emu::ms_text(ns), printf_ms(ns)) << ns;
        }
    }
}

TEST(TimeText, TruncatedAndOtherDecimals) {
    EXPECT_EQ(emu::ms_text(12'345'999, 3, Rounding::down), "12.345");
    EXPECT_EQ(emu::ms_text(999'999, 3, Rounding::down), "0.999");
    EXPECT_EQ(emu::ms_text(12'345'678, 0), "12");
    EXPECT_EQ(emu::ms_text(12'500'000, 0), "12"); // exactly on the tie: to even
    EXPECT_EQ(emu::decimal_text(12'345, 3, 1), "12.3");

    EXPECT_EQ(emu::decimal_text(40'000, 3, 1), "40.0");
    EXPECT_EQ(emu::decimal_text(7, 0, 2), "7.00");
}

TEST(TimeText, MicrosecondsExact) {
    EXPECT_EQ(emu::us_text(0), "0.000");
    EXPECT_EQ(emu::us_text(12'345'678), "12345.678");
    EXPECT_EQ(emu::us_text(1'005), "1.005");
}

TEST(TimeText, SignificantDigitsAsAnOstreamShowsADouble) {
    EXPECT_EQ(emu::ms_significant_text(2'345'678'901), "2345.68");
    EXPECT_EQ(emu::ms_significant_text(12'500'000), "12.5");
    EXPECT_EQ(emu::ms_significant_text(40'000'000), "40");
    EXPECT_EQ(emu::ms_significant_text(999'999'600), "1000");
    EXPECT_EQ(emu::ms_significant_text(12'345), "0.012345");
    EXPECT_EQ(emu::ms_significant_text(123'456'789'000), "123457");
    for (const emu::Ticks ns :
         {emu::Ticks{1'234'567'891}, emu::Ticks{98'765'432}, emu::Ticks{3'000'001},
          emu::Ticks{777'777}, emu::Ticks{45'678'912'345}}) {
        std::ostringstream out;
        out << static_cast<double>(ns) / 1e6;
        EXPECT_EQ(emu::ms_significant_text(ns), out.str()) << ns;
    }
}

} // namespace

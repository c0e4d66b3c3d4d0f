// Tests of the R-I6 batch deck (docs/batch-input.md): "any data entity that can be created
// interactively can be created off line and input as batch data (cards)". Every card type is
// parsed field by field, every error is checked with its message (card number, columns, field),
// and the shipped demonstration deck tapes/decks/manwoman.deck is read as the 2540 would read
// it (80-byte EBCDIC card images) and checked item by item.
#include "animsys/batch/deck.h"
#include "emulator/core/error.h"
#include "emulator/core/host_file.h"
#include "tests/support/deck_cards.h"
#include "tests/support/shipped_deck.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace anim::batch {
namespace {

using test::card;
using test::statement;

std::vector<Card> deck_cards(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) {
        text += line + "\n";
    }
    return cards_from_text(text);
}

Deck parse(const std::vector<std::string>& lines) {
    return parse_deck(deck_cards(lines));
}

// The message of the InputError that parsing throws ("" when it parses).
std::string error_of(const std::vector<std::string>& lines) {
    try {
        parse(lines);
    } catch (const emu::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Deck, RI6UpicCardsGiveHingesAndPoints) {
    const Deck deck = parse({
        statement("UPIC", "NAME=MAN.LEG,POINTS=5,HINGES=3"),
        card({{1, "0"}, {11, "1.5"}, {21, "0"}, {26, "H"}}),    // the pivot, row 2
        card({{1, "-.25"}, {11, "-2."}, {25, "1"}, {26, "H"}}), // row 3, shown
        card({{1, "+1.125"}, {11, "-3"}, {21, "0"}}),           // flesh, beam off
        card({{5, "2.5"}, {15, "-3.0"}, {21, "    1"}}),        // beam on
        card({{1, "0.1"}, {11, "0.1"}, {21, "7"}}),             // reserved line quality
        statement("UPIC", "NAME=.TITLE"),                       // standalone, A blank
        card({{1, "1"}, {11, "1"}, {25, "1"}}),
        card({{1, "END"}}),
    });
    ASSERT_EQ(deck.upics.size(), 2U);
    const UpicItem& leg = deck.upics[0];
    EXPECT_EQ(leg.a, "MAN");
    EXPECT_EQ(leg.b, "LEG");
    EXPECT_EQ(leg.points_estimate, 5);
    EXPECT_EQ(leg.hinges_estimate, 3);
    EXPECT_EQ(leg.card, 1);
    ASSERT_EQ(leg.hinges.size(), 2U);
    EXPECT_EQ(leg.hinges[0].y.text, "1.5");
    EXPECT_EQ(leg.hinges[0].y.value, 1.5);
    EXPECT_FALSE(leg.hinges[0].visible);
    EXPECT_EQ(leg.hinges[1].x.text, "-.25");
    EXPECT_EQ(leg.hinges[1].x.value, -0.25);
    EXPECT_EQ(leg.hinges[1].y.value, -2.0);
    EXPECT_TRUE(leg.hinges[1].visible);
    EXPECT_EQ(leg.hinges[1].card, 3);
    ASSERT_EQ(leg.points.size(), 3U);
    EXPECT_EQ(leg.points[0].x.text, "+1.125");
    EXPECT_EQ(leg.points[0].x.value, 1.125);
    EXPECT_EQ(leg.points[0].y.value, -3.0);
    EXPECT_EQ(leg.points[0].intensity, 0);
    EXPECT_EQ(leg.points[1].x.value, 2.5);
    EXPECT_EQ(leg.points[1].intensity, 1);
    EXPECT_EQ(leg.points[2].x.text, "0.1"); // kept as text: the caller rounds it to X'4019999A'
    EXPECT_EQ(leg.points[2].intensity, 7);
    const UpicItem& title = deck.upics[1];
    EXPECT_EQ(title.a, "");
    EXPECT_EQ(title.b, "TITLE");
    EXPECT_EQ(title.points_estimate, 1); // estimates default to what the deck gives
    EXPECT_EQ(title.hinges_estimate, 1); // the pivot
    EXPECT_TRUE(title.hinges.empty());   // the default pivot (0, 0)
    EXPECT_EQ(deck.cards, 9);
    ASSERT_EQ(deck.order.size(), 2U);
    EXPECT_EQ(deck.order[1].kind, ItemKind::upic);
    EXPECT_EQ(deck.order[1].index, 1U);
}

TEST(Deck, RI6BlankNumericFieldsAreZeroAsInFortran) {
    const Deck deck = parse({statement("UPIC", "NAME=A.B"), card({{21, "1"}}), card({{1, "END"}})});
    ASSERT_EQ(deck.upics[0].points.size(), 1U);
    EXPECT_EQ(deck.upics[0].points[0].x.text, "0");
    EXPECT_EQ(deck.upics[0].points[0].x.value, 0.0);
    EXPECT_EQ(deck.upics[0].points[0].intensity, 1);
}

TEST(Deck, RI6ContinuedStatementsResumeInColumn16) {
    const Deck deck = parse({
        card({{1, "UPIC"}, {10, "NAME=MAN.ARM,"}, {72, "X"}, {73, "ARM00010"}}),
        card({{16, "POINTS=40,"}, {72, "X"}}),
        card({{16, "HINGES=2"}, {30, "A COMMENT AFTER THE OPERANDS"}}),
        card({{1, "FILM"}, {10, "NAME=CHASE,SCENES=(OPEN,"}, {72, "C"}}),
        card({{16, "CHASE,OPEN)"}}),
        card({{1, "END"}}),
    });
    EXPECT_EQ(deck.upics[0].points_estimate, 40);
    EXPECT_EQ(deck.upics[0].hinges_estimate, 2);
    ASSERT_EQ(deck.films.size(), 1U);
    EXPECT_EQ(deck.films[0].name, "CHASE");
    EXPECT_EQ(deck.films[0].scenes, (std::vector<std::string>{"OPEN", "CHASE", "OPEN"}));
    EXPECT_EQ(deck.films[0].card, 4);
}

// R-S1-R-S5: the tree by father names, hinge rows, labels and foreign A names.
TEST(Deck, RI6SpicNodeCards) {
    const Deck deck = parse({
        statement("SPIC", "NAME=MAN"),
        card({{1, "TORSO"}}),
        card({{1, "ARMS"}, {15, "TORSO"}, {26, "L"}}),
        card({{1, "LEFT"}, {15, "ARMS"}, {26, "L"}}),
        card({{1, "BICEP"}, {15, "LEFT"}, {22, "  4"}}), // hinge row 4 of TORSO
        card({{1, "HAND"}, {8, "MANB"}, {15, "BICEP"}, {22, "3"}}),
        card({{1, "LFOOT"}, {8, "MANB"}, {15, "TORSO"}, {24, "5"}}),
        card({{1, "HEAD"}, {8, "MAN"}, {15, "TORSO"}, {22, "2"}}), // own name = blank
        card({{1, "END"}}),
    });
    ASSERT_EQ(deck.spics.size(), 1U);
    const SpicItem& man = deck.spics[0];
    EXPECT_EQ(man.name, "MAN");
    ASSERT_EQ(man.nodes.size(), 7U);
    EXPECT_EQ(man.nodes[0].b, "TORSO");
    EXPECT_EQ(man.nodes[0].father, "");
    EXPECT_EQ(man.nodes[0].hinge, 0);
    EXPECT_TRUE(man.nodes[1].is_label);
    EXPECT_EQ(man.nodes[2].father, "ARMS"); // a label's father is a label
    EXPECT_EQ(man.nodes[3].father, "LEFT");
    EXPECT_EQ(man.nodes[3].hinge, 4); // in TORSO, the nearest UPIC above the labels
    EXPECT_FALSE(man.nodes[3].is_label);
    EXPECT_EQ(man.nodes[4].a, "MANB");
    EXPECT_EQ(man.nodes[4].hinge, 3);
    EXPECT_EQ(man.nodes[5].hinge, 5);
    EXPECT_EQ(man.nodes[6].a, "");
    EXPECT_EQ(man.nodes[6].hinge, 2); // the father's pivot
    EXPECT_EQ(man.nodes[6].card, 8);
    // Row 1, seven nodes and one prefix row for MANB (layouts.md section 3).
    EXPECT_EQ(man.rows_estimate, 9);
}

// R-A1, R-A2, R-A4: names, hinge states, reserved rows and key-frame values.
TEST(Deck, RI6AngleTableRowsAndContinuationCards) {
    const Deck deck = parse({
        statement("ANGT", "NAME=WALK,KEYS=10,ROWS=20"),
        card({{1, "THIGH"}, {8, "F"}, {9, "30"}, {17, "-15.5"}, {25, ".5"}, {65, "8"}}),
        card({{9, "9"}, {17, "10"}}), // key frames 9 and 10
        card({{1, "SHIN"}, {9, "1"}}),
        card({{1, "YAXIS"}, {9, "0.25"}}),
        card({{1, "SCALE"}, {17, "2"}}),
        card({{1, "END"}}),
    });
    ASSERT_EQ(deck.angle_tables.size(), 1U);
    const AngleTableItem& walk = deck.angle_tables[0];
    EXPECT_EQ(walk.keys, 10);
    EXPECT_EQ(walk.rows_estimate, 20);
    ASSERT_EQ(walk.rows.size(), 4U);
    const AngleRow& thigh = walk.rows[0];
    EXPECT_TRUE(thigh.free);
    EXPECT_EQ(thigh.kind, AngleRowKind::segment);
    ASSERT_EQ(thigh.values.size(), 10U);
    EXPECT_EQ(thigh.values[0].value, 30.0);
    EXPECT_EQ(thigh.values[1].value, -15.5);
    EXPECT_EQ(thigh.values[2].value, 0.5);
    EXPECT_EQ(thigh.values[3].text, "0"); // blank: 0
    EXPECT_EQ(thigh.values[7].value, 8.0);
    EXPECT_EQ(thigh.values[8].value, 9.0);
    EXPECT_EQ(thigh.values[9].value, 10.0);
    EXPECT_FALSE(walk.rows[1].free); // locked by default
    EXPECT_EQ(walk.rows[2].kind, AngleRowKind::yaxis);
    EXPECT_EQ(walk.rows[2].values[0].value, 0.25);
    EXPECT_EQ(walk.rows[3].kind, AngleRowKind::scale);
    EXPECT_EQ(walk.rows[3].values[0].text, "1"); // a blank scale is no change
    EXPECT_EQ(walk.rows[3].values[1].value, 2.0);
}

// R-Q3: one statement for each code of layouts.md section 5, with its slot operands.
TEST(Deck, RI6SequenceStatementsOfEveryCode) {
    const Deck deck = parse({
        statement("SEQ", "NAME=SKY,CODE=SA,SET=SKYFS,IF=-2"),
        statement("SEQ", "NAME=MORPH,CODE=SL,FROM=.TITLE,TO=.END,J=12"),
        statement("SEQ", "NAME=STILL,CODE=SM,PIC=MAN"),
        statement("SEQ", "NAME=DRAWN,CODE=SPSS,SET=DRAWFS,SPIC=MAN,IF=1"),
        statement("SEQ", "NAME=RUN,CODE=SPST,SPIC=MAN,ANGT=RUNA,IF=3"),
        statement("SEQ", "NAME=BOTH,CODE=SPSB,SET=RUNFS,SPIC=MAN,ANGT=RUNA"),
        statement("SEQ", "NAME=RUN3,CODE=SSS,SEQ=RUN,IF=0,N0=2,NF=9,NC=3"),
        statement("SEQ", "NAME=TWO,CODE=CSN,SEQS=(SKY,MORPH)"),
        statement("SEQ", "NAME=FIVE,CODE=CSC,SEQS=(RUN,RUN3,BOTH,RUN,RUN)"),
        statement("SEQ", "NAME=MIX,CODE=CSV,SEQS=(SKY,RUN)"),
        statement("SEQ", "NAME=NOARM,CODE=SSDP,SEQ=RUN,NODE=LUPARM,NC=2"),
        statement("SEQ", "NAME=HAT,CODE=SSAP,SEQ=RUN,NODE=HEAD,PIC=MAN.HAT,HINGE=3"),
        card({{1, "SEQ"},
              {10, "NAME=SWAP,CODE=SSRP,SEQ=RUN,NODE=HEAD,PIC=WOMAN,YNODE=HEAD,"},
              {72, "X"}}),
        card({{16, "REPLACE=BRANCH,TAKE=BRANCH"}}),
        statement("SEQ", "NAME=MRUNHT,CODE=SSRS,SEQ=RUN,BRANCH=HEAD,SEQY=HDTURN,HINGE=3"),
        card({{1, "SEQ"}, {10, "NAME=ADDARM,CODE=SSAS,SEQ=RUN,NODE=TRUNK,SEQY=WAVE,"}, {72, "X"}}),
        card({{16, "YBRANCH=RUPARM,HINGE=5,N0=1,NF=4"}}),
        card({{1, "END"}}),
    });
    ASSERT_EQ(deck.sequences.size(), 15U);
    const auto& s = deck.sequences;
    for (std::size_t k = 0; k < s.size(); ++k) {
        EXPECT_EQ(static_cast<std::size_t>(s[k].code), k + 1) << s[k].name;
    }
    EXPECT_EQ(std::string(sequence_code_mnemonic(s[6].code)), "SSS");
    EXPECT_EQ(s[0].frame_set, "SKYFS");
    EXPECT_EQ(s[0].p, -2);
    EXPECT_EQ(s[1].pic, (PicRef{.a = "", .b = "TITLE", .is_upic = true}));
    EXPECT_EQ(s[1].pic_to, (PicRef{.a = "", .b = "END", .is_upic = true}));
    EXPECT_EQ(s[1].p, 12);
    EXPECT_EQ(s[2].pic, (PicRef{.a = "MAN", .b = "", .is_upic = false}));
    EXPECT_EQ(s[3].spic, "MAN");
    EXPECT_EQ(s[4].spic, "MAN");
    EXPECT_EQ(s[4].angle_table, "RUNA");
    EXPECT_EQ(s[4].p, 3);
    EXPECT_EQ(s[5].frame_set, "RUNFS");
    EXPECT_EQ(s[5].p, 0);
    EXPECT_EQ(s[6].sequence, "RUN");
    EXPECT_EQ(s[6].frames.n0, 2);
    EXPECT_EQ(s[6].frames.nf, 9);
    EXPECT_EQ(s[6].frames.nc, 3);
    EXPECT_EQ(s[7].names, (std::vector<std::string>{"SKY", "MORPH"}));
    EXPECT_EQ(s[7].p, 2);
    EXPECT_EQ(s[8].p, 5);
    EXPECT_EQ(s[10].node, "LUPARM");
    EXPECT_EQ(s[10].frames.nc, 2);
    EXPECT_EQ(s[10].frames.n0, 0); // the default
    EXPECT_EQ(s[11].pic, (PicRef{.a = "MAN", .b = "HAT", .is_upic = true}));
    EXPECT_EQ(s[11].hinge, 3);
    EXPECT_EQ(s[12].node_y, "HEAD");
    EXPECT_EQ(s[12].p, 0x03);
    EXPECT_EQ(s[12].hinge, 0); // keep X's HFN
    EXPECT_EQ(s[13].node, "HEAD");
    EXPECT_EQ(s[13].sequence_y, "HDTURN");
    EXPECT_EQ(s[13].node_y, ""); // the whole SPIC
    EXPECT_EQ(s[14].node_y, "RUPARM");
    EXPECT_EQ(s[14].hinge, 5);
    EXPECT_EQ(s[14].frames.nf, 4);
}

// R-T1, R-T4, R-C3: the main card, the Ef card and the continuation (CC) card.
TEST(Deck, RI6ActivityTableRows) {
    const Deck deck = parse({
        statement("ACT", "SCENE=STREET"),
        card({{1, "BWLK"},
              {8, "  1"},
              {12, "BMWLK"},
              {19, "193"},
              {25, "360"},
              {31, "-5.5"},
              {41, "0"},
              {51, "15"},
              {61, "0.5"}}),
        card({{8, "EF"}, {31, "4.0"}, {61, "1.25"}}),
        card({{8, "CC"},
              {11, "PATH1"},
              {18, "SPIN"},
              {25, "GROW"},
              {32, "HILLS"},
              {39, "1.5"},
              {49, "-2"}}),
        card({{1, "WSTD"}, {8, "2"}, {12, "WSTAND"}, {19, "313"}, {25, "408"}}),
        card({{1, "END"}}),
    });
    ASSERT_EQ(deck.activity_tables.size(), 1U);
    const ActivityTableItem& street = deck.activity_tables[0];
    EXPECT_EQ(street.scene, "STREET");
    ASSERT_EQ(street.rows.size(), 2U);
    const ActivityRow& bwlk = street.rows[0];
    EXPECT_EQ(bwlk.name, "BWLK");
    EXPECT_EQ(bwlk.cel, 1);
    EXPECT_EQ(bwlk.sequence, "BMWLK");
    EXPECT_EQ(bwlk.f0, 193);
    EXPECT_EQ(bwlk.ff, 360);
    EXPECT_EQ(bwlk.e0.dx.value, -5.5);
    EXPECT_EQ(bwlk.e0.dtheta.value, 15.0);
    EXPECT_EQ(bwlk.e0.scale.value, 0.5);
    ASSERT_TRUE(bwlk.ef.has_value());
    EXPECT_EQ(bwlk.ef->dx.value, 4.0);
    EXPECT_EQ(bwlk.ef->dy.text, "0");
    EXPECT_EQ(bwlk.ef->scale.value, 1.25);
    ASSERT_TRUE(bwlk.continuation.has_value());
    EXPECT_EQ(bwlk.continuation->tcc, "PATH1");
    EXPECT_EQ(bwlk.continuation->rcc, "SPIN");
    EXPECT_EQ(bwlk.continuation->scc, "GROW");
    EXPECT_EQ(bwlk.continuation->acc, "HILLS");
    EXPECT_EQ(bwlk.continuation->td_x->value, 1.5);
    EXPECT_EQ(bwlk.continuation->td_y->value, -2.0);
    EXPECT_FALSE(bwlk.continuation->mask.has_value());
    EXPECT_EQ(bwlk.continuation->card, 4);
    const ActivityRow& wstd = street.rows[1];
    EXPECT_EQ(wstd.cel, 2);
    EXPECT_EQ(wstd.e0.scale.text, "1"); // blank: no change
    EXPECT_FALSE(wstd.ef.has_value());  // Ef = E0 or the sequence's own: the caller resolves
    EXPECT_FALSE(wstd.continuation.has_value());
}

// R-K1-R-K3: a tracked activity, a mask in the continuation row, contiguous ranges.
TEST(Deck, RI6CameraTableRows) {
    const Deck deck = parse({
        statement("CAMERA", "SCENE=STREET"),
        card({{1, "HLD1"}, {19, "1"}, {25, "192"}}),
        card({{1, "TRK1"}, {12, "BWLK"}, {19, "193"}, {25, "264"}}),
        card({{1, "ZM1"}, {19, "265"}, {25, "336"}, {61, "2"}}),
        card({{8, "EF"}, {61, "0.5"}}),
        card({{8, "CC"}, {11, "PATH2"}, {60, "LENS.IRIS"}}),
        card({{1, "HLD1"}, {19, "340"}, {25, "400"}}), // a gap is allowed; names may repeat
        card({{1, "END"}}),
    });
    ASSERT_EQ(deck.camera_tables.size(), 1U);
    const auto& rows = deck.camera_tables[0].rows;
    ASSERT_EQ(rows.size(), 4U);
    EXPECT_EQ(rows[0].tracked, "");
    EXPECT_EQ(rows[1].tracked, "BWLK");
    EXPECT_EQ(rows[1].f0, 193);
    EXPECT_EQ(rows[2].e0.scale.value, 2.0);
    EXPECT_EQ(rows[2].ef->scale.value, 0.5);
    EXPECT_EQ(rows[2].continuation->tcc, "PATH2");
    EXPECT_EQ(rows[2].continuation->mask, (PicRef{.a = "LENS", .b = "IRIS", .is_upic = true}));
    EXPECT_EQ(rows[3].name, "HLD1");
}

// R-C1: TCC and ACC points as sketched, RCC and SCC values in 8F8 fields.
TEST(Deck, RI6ControlCurves) {
    const Deck deck = parse({
        statement("TCC", "NAME=PATH1,POINTS=10"),
        card({{1, "-6"}, {11, "-3"}}),
        card({{1, "-5.5"}, {11, "-2.75"}}),
        card({{1, "-4"}, {11, "-2"}}),
        statement("ACC", "NAME=HILLS"),
        card({{1, "0"}, {11, "0"}}),
        card({{1, "1"}, {11, "0.5"}}),
        statement("RCC", "NAME=SPIN"),
        card({{1, "5"},
              {9, "5"},
              {17, "5"},
              {25, "5"},
              {33, "5"},
              {41, "5"},
              {49, "5"},
              {57, "-2.5"}}),
        card({{1, "0"}, {9, "1"}}),
        statement("SCC", "NAME=GROW,VALUES=20"),
        card({{1, "1.0"}, {9, "1.1"}, {17, "1.21"}}),
        card({{1, "END"}}),
    });
    ASSERT_EQ(deck.curves.size(), 4U);
    EXPECT_EQ(deck.curves[0].kind, CurveKind::tcc);
    EXPECT_EQ(deck.curves[0].estimate, 10);
    ASSERT_EQ(deck.curves[0].points.size(), 3U);
    EXPECT_EQ(deck.curves[0].points[1].x.value, -5.5);
    EXPECT_EQ(deck.curves[0].points[1].y.value, -2.75);
    EXPECT_EQ(deck.curves[1].kind, CurveKind::acc);
    EXPECT_EQ(deck.curves[1].estimate, 2);
    EXPECT_EQ(deck.curves[2].kind, CurveKind::rcc);
    ASSERT_EQ(deck.curves[2].values.size(), 10U);
    EXPECT_EQ(deck.curves[2].values[7].value, -2.5);
    EXPECT_EQ(deck.curves[2].values[9].value, 1.0);
    EXPECT_EQ(deck.curves[3].kind, CurveKind::scc);
    EXPECT_EQ(deck.curves[3].estimate, 20);
    EXPECT_EQ(deck.curves[3].values[2].text, "1.21");
}

// R-F1, R-F2.
TEST(Deck, RI6ScenesAndFilms) {
    const Deck deck = parse({
        statement("SCENE", "NAME=STREET"),
        statement("SCENE", "NAME=CHAOS"),
        statement("FILM", "NAME=CITY,SCENES=(STREET,CHAOS)"),
        statement("FILM", "NAME=SHORT,SCENES=STREET"),
        card({{1, "* COMMENT CARDS MAY STAND ANYWHERE"}}),
        card({{1, "END"}}),
        card({{1, "* EVEN AFTER THE END"}}),
    });
    ASSERT_EQ(deck.scenes.size(), 2U);
    EXPECT_EQ(deck.scenes[1].name, "CHAOS");
    ASSERT_EQ(deck.films.size(), 2U);
    EXPECT_EQ(deck.films[0].scenes, (std::vector<std::string>{"STREET", "CHAOS"}));
    EXPECT_EQ(deck.films[1].scenes, (std::vector<std::string>{"STREET"}));
    EXPECT_EQ(deck.order.size(), 4U);
    EXPECT_EQ(deck.order[2].kind, ItemKind::film);
}

// FORTRAN F input: a sign, digits and one decimal point; no exponent, no embedded blank.
TEST(Deck, RI6NumbersFollowTheFRulesAndNothingElse) {
    for (const std::string good : {"5", "+5", "-.5", "5.", "  1.25", "007", "-0"}) {
        const Deck deck = parse({statement("TCC", "NAME=P"), card({{1, good}, {11, "1"}}),
                                 card({{1, "0"}, {11, "0"}}), card({{1, "END"}})});
        EXPECT_EQ(deck.curves[0].points[0].x.value, std::stod(good)) << good;
    }
    for (const std::string bad : {"1E2", "1.2.3", "--1", ".", "+", "1,5", "1D0"}) {
        EXPECT_EQ(
            error_of({statement("TCC", "NAME=P"), card({{1, bad}, {11, "1"}}), card({{1, "END"}})}),
            "card 2, columns 1-10 (X): '" + bad +
                "' IS NOT A NUMBER: A SIGN, DIGITS AND ONE DECIMAL POINT ONLY")
            << bad;
    }
    EXPECT_EQ(error_of({statement("TCC", "NAME=P"), card({{1, "1 5"}}), card({{1, "END"}})}),
              "card 2, columns 1-10 (X): '1 5' HAS AN EMBEDDED BLANK");
}

struct ErrorCase {
    std::vector<std::string> cards;
    std::string message;
};

// Every error names the card, the columns and the field; nothing of the deck is returned.
TEST(Deck, RI6ErrorsNameCardColumnsAndField) {
    const std::string end = card({{1, "END"}});
    const std::string upic = statement("UPIC", "NAME=MAN.LEG");
    const std::string spic = statement("SPIC", "NAME=MAN");
    const std::vector<ErrorCase> cases{
        // Names (layouts.md section 1).
        {{statement("SEQ", "NAME=MANRUNHEADTURN,CODE=SPST,SPIC=MAN,ANGT=RUNA"), end},
         "card 1, columns 15-28 (NAME): NAME MANRUNHEADTURN IS LONGER THAN 6 CHARACTERS"},
        {{spic, card({{1, "UPPERARM"}}), end},
         "card 2, columns 1-8 (NODE): NAME UPPERARM IS LONGER THAN 6 CHARACTERS"},
        {{statement("SCENE", "NAME=1ST"), end},
         "card 1, columns 15-17 (NAME): NAME 1ST IS NOT A NAME: A-Z FIRST, THEN A-Z OR 0-9"},
        {{spic, card({{2, "HEAD"}}), end},
         "card 2, columns 1-6 (NODE): THE NAME MUST BEGIN IN COLUMN 1 (LEFT-JUSTIFIED)"},
        {{statement("UPIC", "NAME=LEG"), end},
         "card 1, columns 10-17 (NAME): A UPIC IS NAMED A.B, OR .B WHEN IT BELONGS TO NO SPIC"},
        // The deck's structure.
        {{statement("PICTURE", "NAME=X"), end},
         "card 1, columns 1-8 (KEYWORD): UNKNOWN KEYWORD PICTURE"},
        {{upic, card({{1, "0"}, {11, "0"}}), statement("SPIK", "NAME=MAN"), end},
         "card 3, columns 1-8 (KEYWORD): UNKNOWN KEYWORD SPIK"},
        {{card({{1, "1.0"}, {11, "2.0"}}), end},
         "card 1, columns 1-8 (KEYWORD): A CONTROL STATEMENT IS EXPECTED: A KEYWORD IN COLUMNS "
         "1-8"},
        {{statement("SCENE", "NAME=S"), card({{1, "BWLK"}, {19, "1"}}), end},
         "card 2, columns 1-8 (KEYWORD): SCENE TAKES NO DATA CARDS"},
        {{statement("SCENE", "NAME=S")},
         "card 1, columns 1-8 (END): THE DECK ENDS WITHOUT AN END STATEMENT"},
        {{upic, "", end}, "card 2, columns 1-72: A BLANK CARD (A ZERO IS PUNCHED AS 0)"},
        {{end, statement("SCENE", "NAME=S")},
         "card 2, columns 1-72: A CARD FOLLOWS THE END STATEMENT"},
        {{std::string(81, 'X')}, "card 1, columns 81-81: A CARD HAS 80 COLUMNS"},
        {{card({{1, "END"}, {10, "NOW"}})},
         "card 1, columns 10-12 (OPERANDS): OPERAND NOW IS NOT OF THE FORM KEY=VALUE"},
        // Control statements (GC28-6586 conventions).
        {{card({{1, "UPIC"}, {10, "NAME=A.B"}, {72, "X"}}), card({{16, "POINTS=4"}}), end},
         "card 1, columns 10-71 (OPERANDS): A CONTINUED STATEMENT MUST BREAK AFTER A COMMA"},
        {{card({{1, "UPIC"}, {10, "NAME=A.B,"}, {72, "X"}}), card({{10, "POINTS=4"}}), end},
         "card 2, columns 1-15 (CONTINUATION): A CONTINUATION CARD IS BLANK IN COLUMNS 1-15"},
        {{card({{1, "UPIC"}, {10, "NAME=A.B,"}, {72, "X"}}), card({{17, "POINTS=4"}}), end},
         "card 2, column 16 (CONTINUATION): THE CONTINUED OPERANDS BEGIN IN COLUMN 16"},
        {{card({{1, "UPIC"}, {10, "NAME=A.B,"}, {72, "X"}})},
         "card 1, column 72 (CONTINUATION): THE DECK ENDS IN A CONTINUED STATEMENT"},
        {{statement("UPIC", "NAME=A.B,NAME=A.C"), end},
         "card 1, columns 19-26 (NAME): OPERAND NAME= IS GIVEN TWICE"},
        {{statement("UPIC", "NAME=A.B,,POINTS=3"), end},
         "card 1, column 19 (OPERANDS): AN OPERAND IS MISSING (TWO COMMAS?)"},
        {{statement("UPIC", "NAME=A.B,ROWS=3"), end},
         "card 1, columns 19-24 (ROWS): UPIC TAKES NO ROWS= OPERAND"},
        {{statement("FILM", "NAME=F,SCENES=(A,B"), end},
         "card 1, columns 17-27 (SCENES): THE LIST HAS NO CLOSING )"},
        {{card({{1, "SCENE"}, {11, "NAME=S"}}), end},
         "card 1, columns 10-71 (OPERANDS): THE OPERANDS BEGIN IN COLUMN 10"},
        {{statement("FILM", "NAME=F"), end},
         "card 1, columns 10-71 (OPERANDS): FILM NEEDS SCENES="},
        // Sequences (layouts.md section 5).
        {{statement("SEQ", "NAME=RUN,CODE=SPST,SPIC=MAN,IF=3"), end},
         "card 1, columns 10-71 (OPERANDS): SPST NEEDS ANGT="},
        {{statement("SEQ", "NAME=RUN,CODE=SPST,SPIC=MAN,ANGT=RUNA,SET=FS"), end},
         "card 1, columns 48-53 (SET): SPST TAKES NO SET= OPERAND"},
        {{statement("SEQ", "NAME=ALL,CODE=CSN,SEQS=(A,B,C,D,E,F)"), end},
         "card 1, columns 28-45 (SEQS): CSN CONCATENATES 2 TO 5 SEQUENCES, NOT 6"},
        {{statement("SEQ", "NAME=ONE,CODE=CSC,SEQS=A"), end},
         "card 1, columns 28-33 (SEQS): CSC CONCATENATES 2 TO 5 SEQUENCES, NOT 1"},
        {{statement("SEQ", "NAME=RUN,CODE=SPST,SPIC=MAN,ANGT=RUNA,IF=200"), end},
         "card 1, columns 51-53 (IF): IF=200 IS OUT OF RANGE -128 TO 127"},
        {{statement("SEQ", "NAME=R,CODE=SSS,SEQ=RUN,N0=9,NF=3"), end},
         "card 1, columns 39-42 (NF): N0=9 IS AFTER NF=3"},
        {{statement("SEQ", "NAME=M,CODE=SL,FROM=MAN,TO=.END"), end},
         "card 1, columns 25-32 (FROM): SL STARTS FROM A UPIC: A.B, OR .B WHEN IT BELONGS TO NO "
         "SPIC"},
        {{statement("SEQ", "NAME=H,CODE=SSAP,SEQ=RUN,NODE=HEAD,PIC=MAN.HAT"), end},
         "card 1, columns 10-71 (OPERANDS): SSAP NEEDS HINGE="},
        {{statement("SEQ", "NAME=H,CODE=SSAP,SEQ=RUN,NODE=HEAD,PIC=MAN.HAT,HINGE=1"), end},
         "card 1, column 63 (HINGE): HINGE=1 IS OUT OF RANGE 2 TO 32767"},
        {{statement("SEQ", "NAME=X,CODE=SX"), end},
         "card 1, columns 17-23 (CODE): CODE=SX IS NOT A SEQUENCE CODE: SA SL SM SPSS SPST SPSB "
         "SSS CSN CSC CSV SSDP SSAP SSRP SSRS SSAS"},
        {{statement("SEQ", "NAME=S,CODE=SSRP,SEQ=RUN,NODE=HEAD,PIC=WOMAN,TAKE=ALL"), end},
         "card 1, columns 60-62 (TAKE): TAKE=ALL IS NEITHER NODE NOR BRANCH"},
        // SPICs (layouts.md section 3, R-S1-R-S4).
        {{spic, card({{1, "TORSO"}}), card({{1, "HEAD"}, {15, "NECK"}, {22, "3"}}), end},
         "card 3, columns 15-20 (FATHER): FATHER NECK NAMES NO EARLIER NODE OF SPIC MAN"},
        {{spic, card({{1, "TORSO"}}), card({{1, "HEAD"}, {15, "TORSO"}, {22, "3"}}),
          card({{1, "HEAD"}, {15, "TORSO"}, {22, "4"}}), end},
         "card 4, columns 1-6 (NODE): NODE HEAD IS ALREADY IN SPIC MAN (card 3)"},
        {{spic, card({{1, "TORSO"}}), card({{1, "HEAD"}, {15, "TORSO"}, {22, "1"}}), end},
         "card 3, columns 22-24 (HINGE): HINGE ROW 1 IS NOT A HINGE ROW: ROW 2 IS THE PIVOT, ROW 1 "
         "THE HEADER"},
        {{spic, card({{1, "TORSO"}}), card({{1, "HEAD"}, {15, "TORSO"}}), end},
         "card 3, columns 22-24 (HINGE): NODE HEAD NEEDS THE ROW OF ITS HINGE IN THE FATHER'S "
         "UPIC"},
        {{spic, card({{1, "TORSO"}, {15, "MAN"}}), end},
         "card 2, columns 15-20 (FATHER): THE FIRST NODE IS THE PRINCIPAL NODE AND HAS NO FATHER"},
        {{spic, card({{1, "TORSO"}}), card({{1, "HEAD"}}), end},
         "card 3, columns 15-20 (FATHER): ONLY THE FIRST NODE, THE PRINCIPAL NODE, HAS NO FATHER"},
        {{spic, card({{1, "TORSO"}}), card({{1, "ARMS"}, {8, "MANB"}, {15, "TORSO"}, {26, "L"}}),
          end},
         "card 3, columns 8-13 (A): A LABEL NAMES NO UPIC: COLUMNS 8-13 ARE BLANK"},
        {{spic, card({{1, "TORSO"}, {22, "2"}}), end},
         "card 2, columns 22-24 (HINGE): NODE TORSO HAS NO UPIC ABOVE IT AND SO NO HINGE ROW"},
        {{spic, card({{1, "SCALE"}}), end},
         "card 2, columns 1-6 (NODE): SCALE IS RESERVED FOR ANGLE TABLES AND CANNOT NAME A NODE"},
        {{spic, end}, "card 1, columns 10-71 (OPERANDS): SPIC MAN HAS NO NODE CARDS"},
        {{statement("SPIC", "NAME=MAN,ROWS=2"), card({{1, "TORSO"}}),
          card({{1, "HEAD"}, {15, "TORSO"}, {22, "2"}}), end},
         "card 1, columns 19-24 (ROWS): ROWS=2 IS LESS THAN THE 3 ROWS (HEADER, NODES, PREFIXES) "
         "THE DECK GIVES"},
        {{statement("UPIC", "NAME=MAN.TORSO"), card({{1, "0"}, {11, "0"}, {26, "H"}}),
          card({{1, "0"}, {11, "1"}, {26, "H"}}), spic, card({{1, "TORSO"}}),
          card({{1, "HEAD"}, {15, "TORSO"}, {22, "4"}}), end},
         "card 6, columns 22-24 (HINGE): ROW 4 IS NOT A HINGE OF UPIC MAN.TORSO (card 1), WHOSE "
         "HINGES ARE ROWS 2-3"},
        // UPIC cards (layouts.md section 2).
        {{upic, card({{1, "0"}, {11, "0"}, {21, "-1"}}), end},
         "card 2, columns 21-25 (I): INTENSITY -1 IS NOT 0 (OFF), 1 (ON) OR 2-32767"},
        {{upic, card({{1, "0"}, {11, "0"}, {21, "2"}, {26, "H"}}), end},
         "card 2, columns 21-25 (I): A HINGE IS SHOWN (1) OR NOT (0), NOT 2"},
        {{upic, card({{1, "0"}, {11, "0"}, {26, "P"}}), end},
         "card 2, column 26 (KIND): 'P' IS NEITHER BLANK (A POINT) NOR H (A HINGE)"},
        {{upic, card({{1, "0"}, {11, "0"}, {30, "1"}}), end},
         "card 2, column 30: '1' IS PUNCHED OUTSIDE EVERY FIELD"},
        {{statement("UPIC", "NAME=A.B,POINTS=1"), card({{1, "0"}}), card({{1, "1"}}), end},
         "card 1, columns 19-26 (POINTS): POINTS=1 IS LESS THAN THE 2 POINTS THE DECK GIVES"},
        {{upic, card({{1, "0"}}), upic, card({{1, "1"}}), end},
         "card 3, columns 10-21 (NAME): UPIC MAN.LEG IS ALREADY IN THIS DECK (card 1)"},
        // Angle tables (layouts.md section 4).
        {{statement("ANGT", "NAME=RUNA,KEYS=3"),
          card({{1, "THIGH"}, {9, "1"}, {17, "2"}, {25, "3"}, {33, "4"}}), end},
         "card 2, columns 33-40 (V4): ROW THIGH HAS MORE VALUES THAN THE 3 KEYS"},
        {{statement("ANGT", "NAME=RUNA,KEYS=8"), card({{1, "THIGH"}, {9, "1"}}), card({{9, "9"}}),
          end},
         "card 3, columns 9-16 (V9): ROW THIGH HAS MORE VALUES THAN THE 8 KEYS"},
        {{statement("ANGT", "NAME=RUNA,KEYS=2"), card({{1, "YAXIS"}, {8, "L"}, {9, "1"}}), end},
         "card 2, column 8 (STATE): YAXIS IS A RESERVED ROW AND HAS NO HINGE STATE"},
        {{statement("ANGT", "NAME=RUNA,KEYS=2"), card({{1, "THIGH"}, {8, "X"}, {9, "1"}}), end},
         "card 2, column 8 (STATE): 'X' IS NOT A HINGE STATE: L (LOCKED) OR F (FREE)"},
        {{statement("ANGT", "NAME=RUNA,KEYS=2"), card({{9, "1"}}), end},
         "card 2, columns 1-8 (NAME): A CONTINUATION CARD BEFORE THE FIRST ROW"},
        {{statement("ANGT", "NAME=RUNA"), card({{1, "THIGH"}}), end},
         "card 1, columns 10-71 (OPERANDS): ANGT NEEDS KEYS="},
        {{statement("ANGT", "NAME=RUNA,KEYS=2"), card({{1, "SCALE"}, {9, "0"}}), end},
         "card 2, columns 9-16 (V1): SCALE 0 MUST BE GREATER THAN 0"},
        // Activity and camera tables (layouts.md sections 7, 8).
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "1"}, {12, "BMWLK"}, {19, "360"}, {25, "193"}}), end},
         "card 2, columns 19-29 (F0-FF): F0 360 IS AFTER FF 193"},
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "0"}, {12, "BMWLK"}, {19, "1"}, {25, "9"}}), end},
         "card 2, columns 8-10 (CEL): THE CEL LEVEL IS 1 (THE FOREGROUND) OR MORE"},
        {{statement("ACT", "SCENE=S"), card({{8, "EF"}, {31, "1"}}), end},
         "card 2, columns 8-9 (EF): THE EF CARD MUST FOLLOW ITS MAIN CARD"},
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "1"}, {12, "B"}, {19, "1"}, {25, "9"}}),
          card({{8, "CC"}, {11, "PATH"}, {60, "LENS.IRIS"}}), end},
         "card 3, columns 60-72 (MASK): A MASK BELONGS TO A CAMERA INSTRUCTION, NOT AN ACTIVITY"},
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "1"}, {12, "B"}, {19, "1"}, {25, "9"}}),
          card({{8, "CC"}, {18, "SPIN"}, {39, "1"}, {49, "1"}}), end},
         "card 3, columns 39-58 (TDX-TDY): A TIE-DOWN POINT NEEDS A TCC"},
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "1"}, {12, "B"}, {19, "1"}, {25, "9"}}),
          card({{1, "BWLK"}, {8, "1"}, {12, "B"}, {19, "1"}, {25, "9"}}), end},
         "card 3, columns 1-6 (NAME): ACTIVITY BWLK IS ALREADY IN SCENE S (card 2)"},
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "1"}, {12, "B"}, {19, "1"}, {25, "9"}, {61, "-1"}}), end},
         "card 2, columns 61-70 (S0): SCALE -1 MUST BE GREATER THAN 0"},
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "1"}, {12, "B"}, {19, "1"}, {25, "9"}}), card({{8, "XX"}}), end},
         "card 3, columns 1-9: A TABLE CARD HAS A NAME IN COLUMNS 1-6, OR EF OR CC IN COLUMNS 8-9"},
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "1"}, {12, "B"}, {19, "1"}, {25, "9"}}),
          card({{8, "CC"}, {11, "PATHWAY"}}), end},
         "card 3, columns 11-17 (TCC): NAME PATHWAY IS LONGER THAN 6 CHARACTERS"},
        {{statement("ACT", "SCENE=S"),
          card({{1, "BWLK"}, {8, "1"}, {12, "BMWALKS"}, {19, "    1"}, {25, "9"}}), end},
         "card 2, columns 12-18 (SEQ): NAME BMWALKS IS LONGER THAN 6 CHARACTERS"},
        {{statement("CAMERA", "SCENE=S"), card({{1, "HLD1"}, {19, "1"}, {25, "192"}}),
          card({{1, "ZM1"}, {19, "150"}, {25, "264"}}), end},
         "card 3, columns 19-29 (F0-FF): FRAMES 150-264 OVERLAP CAMERA INSTRUCTION HLD1 (card 2, "
         "FRAMES 1-192)"},
        {{statement("CAMERA", "SCENE=S"), card({{1, "HLD1"}, {19, "1"}, {25, "9"}}),
          card({{8, "CC"}, {60, "IRIS"}}), end},
         "card 3, columns 60-72 (MASK): IRIS IS NOT A UPIC NAME: A UPIC IS A.B, OR .B WHEN IT "
         "BELONGS TO NO SPIC"},
        // Control curves (layouts.md section 9).
        {{statement("TCC", "NAME=PATH"), card({{1, "0"}, {11, "0"}}), end},
         "card 1, columns 10-71 (OPERANDS): TCC PATH NEEDS 2 POINTS OR MORE"},
        {{statement("SCC", "NAME=GROW"), card({{1, "1"}, {9, "0"}}), end},
         "card 2, columns 9-16 (V2): SCALE 0 MUST BE GREATER THAN 0"},
        {{statement("RCC", "NAME=SPIN"), card({{1, "1"}, {17, "2"}}), end},
         "card 2, columns 9-16 (V2): A BLANK FIELD BEFORE THE LAST VALUE OF THE CARD: PUNCH EVERY "
         "VALUE"},
        {{statement("RCC", "NAME=SPIN"), card({{1, "1"}}), statement("SCC", "NAME=SPIN"),
          card({{1, "1"}}), end},
         "card 3, columns 10-18 (NAME): CONTROL CURVE SPIN IS ALREADY IN THIS DECK (card 1)"},
    };
    for (const ErrorCase& c : cases) {
        EXPECT_EQ(error_of(c.cards), c.message) << c.cards.front();
    }
}

// The card's ident (columns 73-80) is quoted so that the operator finds the card in the tray.
TEST(Deck, RI6MessagesQuoteTheIdent) {
    EXPECT_EQ(error_of({card({{1, "SCENE"}, {10, "NAME=STREETS1"}, {73, "SCN00010"}}),
                        card({{1, "END"}})}),
              "card 1, columns 15-22 (NAME): NAME STREETS1 IS LONGER THAN 6 CHARACTERS "
              "[SCN00010]");
}

TEST(Deck, RI6CardsFromTextAndFromEbcdicImages) {
    const std::vector<Card> cards = cards_from_text("END\r\n* X\n");
    ASSERT_EQ(cards.size(), 2U);
    EXPECT_EQ(cards[0].text.size(), 80U);
    EXPECT_EQ(cards[0].text.substr(0, 4), "END ");
    EXPECT_EQ(cards[1].number, 2);
    std::array<std::uint8_t, 80> image{};
    image.fill(0x40);                                  // EBCDIC blank
    image[0] = 0xC5, image[1] = 0xD5, image[2] = 0xC4; // E N D
    const Card end = card_from_image(7, image);
    EXPECT_EQ(end.number, 7);
    EXPECT_EQ(end.text, "END" + std::string(77, ' '));
    EXPECT_EQ(parse_deck(std::vector<Card>{end}).cards, 7);
}

// Every example deck of docs/batch-input.md (a ``` block that begins with a control statement)
// parses once END is added: the documentation and the parser agree.
TEST(Deck, RI6DocumentedExamplesParse) {
    const std::string doc =
        emu::read_host_file(test::source_root() / "docs" / "batch-input.md", "doc");
    std::vector<std::vector<std::string>> blocks;
    bool inside = false;
    std::size_t start = 0;
    while (start < doc.size()) {
        const std::size_t end = std::min(doc.find('\n', start), doc.size());
        const std::string line = doc.substr(start, end - start);
        start = end + 1;
        if (line.starts_with("```")) {
            inside = !inside;
            if (inside) {
                blocks.emplace_back();
            }
        } else if (inside) {
            blocks.back().push_back(line);
        }
    }
    int examples = 0;
    for (std::vector<std::string> block : blocks) {
        const bool deck = !block.empty() && block.front().size() > 9 && block.front()[0] >= 'A' &&
                          block.front()[0] <= 'Z' &&
                          std::none_of(block.begin(), block.end(), [](const std::string& l) {
                              return l.find('|') != std::string::npos;
                          });
        if (!deck || block.front().starts_with("card ")) {
            continue;
        }
        block.push_back("END");
        EXPECT_EQ(error_of(block), "") << block.front();
        ++examples;
    }
    EXPECT_EQ(examples, 5); // the FILM continuation, UPIC, SPIC, ANGT, ACT
}

// ---- the shipped deck: tapes/decks/manwoman.deck ----

const UpicItem& upic_named(const Deck& deck, const std::string& a, const std::string& b) {
    const auto it = std::find_if(deck.upics.begin(), deck.upics.end(),
                                 [&](const UpicItem& u) { return u.a == a && u.b == b; });
    EXPECT_NE(it, deck.upics.end()) << a << "." << b;
    return *it;
}

// R-I6, R-Q6: the MAN, the WOMAN with the same 16 B names, RUNA and RUN (the main job maps RUN
// onto WOMAN as WOMRUN).
TEST(Deck, RI6ShippedManWomanDeckParses) {
    const Deck deck = test::shipped_deck();
    EXPECT_EQ(deck.upics.size(), 32U);
    ASSERT_EQ(deck.spics.size(), 2U);
    EXPECT_EQ(deck.spics[0].name, "MAN");
    EXPECT_EQ(deck.spics[1].name, "WOMAN");
    std::vector<std::set<std::string>> names;
    for (const SpicItem& spic : deck.spics) {
        EXPECT_EQ(spic.nodes.size(), 16U) << spic.name;
        EXPECT_EQ(spic.rows_estimate, 18) << spic.name; // fig 4.3: 18 rows for a 16-limb man
        std::set<std::string> b;
        for (const SpicNode& node : spic.nodes) {
            EXPECT_FALSE(node.is_label);
            EXPECT_EQ(node.a, "") << node.b; // every UPIC is the SPIC's own
            b.insert(node.b);
        }
        EXPECT_EQ(b.size(), 16U);
        names.push_back(b);
    }
    EXPECT_EQ(names[0], names[1]); // motion mapping by B names (R-Q6)
    EXPECT_EQ(names[0].count("LTHIGH"), 1U);
    EXPECT_EQ(names[0].count("RUPARM"), 1U);
    EXPECT_EQ(deck.spics[0].nodes[0].b, "TRUNK");

    ASSERT_EQ(deck.angle_tables.size(), 1U);
    const AngleTableItem& runa = deck.angle_tables[0];
    EXPECT_EQ(runa.name, "RUNA");
    EXPECT_EQ(runa.keys, 6);
    EXPECT_EQ(runa.rows_estimate, 17);
    EXPECT_EQ(runa.rows.size(), 11U);
    const auto yaxis = std::find_if(runa.rows.begin(), runa.rows.end(), [](const AngleRow& r) {
        return r.kind == AngleRowKind::yaxis;
    });
    ASSERT_NE(yaxis, runa.rows.end());
    double rise = 0.0;
    for (const Decimal& v : yaxis->values) {
        rise += v.value;
    }
    EXPECT_NEAR(rise, 0.0, 1e-9); // the cycle closes (R-Q1)
    for (const AngleRow& row : runa.rows) {
        if (row.kind == AngleRowKind::segment) {
            EXPECT_EQ(names[0].count(row.name), 1U) << row.name;
        }
    }

    ASSERT_EQ(deck.sequences.size(), 1U);
    EXPECT_EQ(deck.sequences[0].name, "RUN");
    EXPECT_EQ(deck.sequences[0].code, SequenceCode::SPST);
    EXPECT_EQ(deck.sequences[0].spic, "MAN");
    EXPECT_EQ(deck.sequences[0].angle_table, "RUNA");
    EXPECT_EQ(deck.sequences[0].p, 3);
}

// The drawings: inside the picture area, 5.95 and 5.67 inches tall, and every son's pivot on the
// father's hinge it names (R-S2), so that the figures are joined as stored.
TEST(Deck, RI6ShippedFiguresAreJoinedAtTheirHinges) {
    const Deck deck = test::shipped_deck();
    ASSERT_EQ(deck.spics.size(), 2U); // MAN and WOMAN, each checked below
    for (const SpicItem& spic : deck.spics) {
        double top = -100.0, bottom = 100.0;
        for (const SpicNode& node : spic.nodes) {
            const UpicItem& u = upic_named(deck, spic.name, node.b);
            ASSERT_FALSE(u.hinges.empty());
            EXPECT_GE(u.points.size(), 3U) << node.b;
            for (const UpicPoint& p : u.points) {
                EXPECT_LE(std::abs(p.x.value), 6.0);
                EXPECT_LE(std::abs(p.y.value), 4.5);
                top = std::max(top, p.y.value);
                bottom = std::min(bottom, p.y.value);
            }
            if (node.father.empty()) {
                continue;
            }
            const UpicItem& father = upic_named(deck, spic.name, node.father);
            const auto row = static_cast<std::size_t>(node.hinge - 2);
            ASSERT_LT(row, father.hinges.size()) << node.b;
            EXPECT_EQ(u.hinges[0].x.value, father.hinges[row].x.value) << node.b;
            EXPECT_EQ(u.hinges[0].y.value, father.hinges[row].y.value) << node.b;
        }
        // The lowest points at y -3 for both, the highest at 2.95 (MAN) and 2.67 (WOMAN).
        EXPECT_DOUBLE_EQ(bottom, -3.0) << spic.name;
        EXPECT_DOUBLE_EQ(top, spic.name == "MAN" ? 2.95 : 2.67) << spic.name;
    }
}

} // namespace
} // namespace anim::batch

// The primary sequences' SEQ statements (docs/batch-input.md "SEQ"; docs/layouts.md section 5;
// thesis chapter 3 section C, l. 2870-3041): SA (SET=, IF=), SL (FROM=, TO=, J=), SM (PIC=), SPSS
// (SET=, SPIC=, IF=), SPST (SPIC=, ANGT=, IF=) and SPSB (SET=, SPIC=, ANGT=, IF=): parsed, their
// referees checked by the LOAD job, their entries made.
#include "animsys/batch/deck_sequences.h"

#include <array>

namespace anim::batch::detail {

namespace {

void parse_sa(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SET", "IF"}, c.what);
    c.item.frame_set = c.name("SET");
    c.interpolation();
}

int check_sa(SequenceReferees& r, const SequenceItem& q) {
    return with_interpolation(r.frame_set(0x01), q.p);
}

SequenceEntry entry_sa(const SequenceItem& s) {
    return SequenceEntry::sa(s.name, s.frame_set, s.p);
}

void parse_sl(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "FROM", "TO", "J"}, c.what);
    const Operand& from = c.st.required("FROM", c.what);
    c.item.pic = pic_value(from);
    if (!c.item.pic.is_upic) {
        fail(*from.card, from.from, from.to, "FROM",
             "SL STARTS FROM A UPIC: A.B, OR .B WHEN IT BELONGS TO NO SPIC");
    }
    c.item.pic_to = c.picture("TO");
    if (const Operand* j = c.st.find("J")) {
        c.item.p = int_value(*j, 0, 255);
    }
}

// UPICX, j interpolations, then UPICY or the frame set's frames (fig 3.13).
int check_sl(SequenceReferees& r, const SequenceItem& q) {
    (void)r.picture("FROM", q.pic, false);
    const int to = r.picture("TO", q.pic_to, false);
    return q.p + 1 + (q.pic_to.is_upic ? 1 : to);
}

SequenceEntry entry_sl(const SequenceItem& s) {
    return SequenceEntry::sl(s.name, pic_name(s.pic), pic_name(s.pic_to), s.p);
}

void parse_sm(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "PIC"}, c.what);
    c.item.pic = c.picture("PIC");
}

int check_sm(SequenceReferees& r, const SequenceItem& q) {
    (void)r.picture("PIC", q.pic, true);
    return 1;
}

SequenceEntry entry_sm(const SequenceItem& s) {
    return SequenceEntry::sm(s.name, pic_name(s.pic));
}

void parse_spss(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SET", "SPIC", "IF"}, c.what);
    c.item.frame_set = c.name("SET");
    c.item.spic = c.optional_name("SPIC");
    c.interpolation();
}

int check_spss(SequenceReferees& r, const SequenceItem& q) {
    const int frames = with_interpolation(r.frame_set(0x02), q.p);
    if (!q.spic.empty()) {
        r.spic("SPIC", q.spic);
    }
    return frames;
}

SequenceEntry entry_spss(const SequenceItem& s) {
    return SequenceEntry::spss(s.name, s.frame_set, s.spic, s.p);
}

void parse_spst(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SPIC", "ANGT", "IF"}, c.what);
    c.item.spic = c.name("SPIC");
    c.item.angle_table = c.name("ANGT");
    c.interpolation();
}

// SPST and SPSB: the SPIC, the table's key frames with IF, and R-A6's notes.
int check_posed(SequenceReferees& r, const SequenceItem& q) {
    r.spic("SPIC", q.spic);
    const int frames = with_interpolation(r.angle_table(), q.p);
    r.angle_names();
    return frames;
}

SequenceEntry entry_spst(const SequenceItem& s) {
    return SequenceEntry::spst(s.name, s.spic, s.angle_table, s.p);
}

void parse_spsb(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SET", "SPIC", "ANGT", "IF"}, c.what);
    c.item.frame_set = c.name("SET");
    c.item.spic = c.name("SPIC");
    c.item.angle_table = c.name("ANGT");
    c.interpolation();
}

int check_spsb(SequenceReferees& r, const SequenceItem& q) {
    (void)r.frame_set(0x02);
    return check_posed(r, q);
}

SequenceEntry entry_spsb(const SequenceItem& s) {
    return SequenceEntry::spsb(s.name, s.frame_set, s.spic, s.angle_table, s.p);
}

using C = SequenceCode;
constexpr std::array<SequenceCardKind, 6> kinds{{
    {C::SA, parse_sa, check_sa, entry_sa},
    {C::SL, parse_sl, check_sl, entry_sl},
    {C::SM, parse_sm, check_sm, entry_sm},
    {C::SPSS, parse_spss, check_spss, entry_spss},
    {C::SPST, parse_spst, check_posed, entry_spst},
    {C::SPSB, parse_spsb, check_spsb, entry_spsb},
}};

} // namespace

std::span<const SequenceCardKind> primary_sequence_cards() {
    return kinds;
}

} // namespace anim::batch::detail

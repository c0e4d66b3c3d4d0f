// The secondary sequences' SEQ statements (docs/batch-input.md "SEQ"; docs/layouts.md section
// 5; thesis chapter 3 section C, l. 3060-3338): SSS (SEQ=, IF=, N0= NF= NC=), the concatenations
// CSN, CSC, CSV (SEQS=) and the structural SSDP (SEQ=, NODE=), SSAP (PIC=, HINGE=), SSRP (PIC=,
// YNODE=, REPLACE=, TAKE=), SSRS (BRANCH=, SEQY=, YBRANCH=) and SSAS (NODE=, SEQY=, YBRANCH=):
// parsed, their referees checked by the LOAD job, their entries made.
#include "animsys/batch/deck_sequences.h"

#include <algorithm>
#include <array>
#include <utility>

namespace anim::batch::detail {

namespace {

std::uint16_t hinge_of(const SequenceItem& s) {
    return static_cast<std::uint16_t>(s.hinge);
}

void parse_sss(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SEQ", "IF", "N0", "NF", "NC"}, c.what);
    c.item.sequence = c.name("SEQ");
    c.interpolation();
    c.frames();
}

int check_sss(SequenceReferees& r, const SequenceItem& q) {
    const int base = r.sequence("SEQ", q.sequence);
    const int n0 = q.frames.n0 > 0 ? q.frames.n0 : 1;
    const int nf = q.frames.nf > 0 ? std::min(q.frames.nf, base) : base;
    return with_interpolation(std::max(nf - n0 + 1, 0) * std::max(q.frames.nc, 1), q.p);
}

SequenceEntry entry_sss(const SequenceItem& s) {
    return SequenceEntry::sss(s.name, s.sequence, frames_of(s.frames), s.p);
}

void parse_concatenation(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SEQS"}, c.what);
    const Operand& seqs = c.st.required("SEQS", c.what);
    if (seqs.values.size() < 2 || seqs.values.size() > 5) {
        fail(*seqs.card, seqs.from, seqs.to, "SEQS",
             c.what + " CONCATENATES 2 TO 5 SEQUENCES, NOT " + std::to_string(seqs.values.size()));
    }
    for (const Value& v : seqs.values) {
        c.item.names.push_back(name_value(v, "SEQS"));
    }
    c.item.p = static_cast<int>(c.item.names.size());
}

int check_concatenation(SequenceReferees& r, const SequenceItem& q) {
    int frames = 0;
    for (const std::string& name : q.names) {
        frames += r.sequence("SEQS", name);
    }
    return frames;
}

SequenceEntry entry_concatenation(const SequenceItem& s) {
    return SequenceEntry::concatenation(s.code, s.name, s.names);
}

// The structural secondaries keep their base's frame count.
int check_base(SequenceReferees& r, const SequenceItem& q) {
    return r.sequence("SEQ", q.sequence);
}

void parse_ssdp(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SEQ", "NODE", "N0", "NF", "NC"}, c.what);
    c.item.sequence = c.name("SEQ");
    c.item.node = c.name("NODE");
    c.frames();
}

SequenceEntry entry_ssdp(const SequenceItem& s) {
    return SequenceEntry::ssdp(s.name, s.sequence, s.node, frames_of(s.frames));
}

void parse_ssap(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SEQ", "NODE", "PIC", "HINGE", "N0", "NF", "NC"}, c.what);
    c.item.sequence = c.name("SEQ");
    c.item.node = c.name("NODE");
    c.item.pic = c.picture("PIC");
    c.hinge(true);
    c.frames();
}

// SSAP, SSRP: the picture added or put in, then the base.
int check_with_picture(SequenceReferees& r, const SequenceItem& q) {
    (void)r.picture("PIC", q.pic, true);
    return check_base(r, q);
}

SequenceEntry entry_ssap(const SequenceItem& s) {
    return SequenceEntry::ssap(s.name, s.sequence, s.node, pic_name(s.pic), frames_of(s.frames),
                               hinge_of(s));
}

void parse_ssrp(SequenceCard& c) {
    c.st.allow_only({"NAME", "CODE", "SEQ", "NODE", "PIC", "YNODE", "HINGE", "REPLACE", "TAKE",
                     "N0", "NF", "NC"},
                    c.what);
    c.item.sequence = c.name("SEQ");
    c.item.node = c.name("NODE");
    c.item.pic = c.picture("PIC");
    c.item.node_y = c.optional_name("YNODE");
    c.hinge(false);
    // P bits (layouts.md section 5): X'01' replace the branch X, X'02' take the branch Y.
    for (auto [key, bit] : {std::pair{"REPLACE", 0x01}, std::pair{"TAKE", 0x02}}) {
        if (const Operand* op = c.st.find(key)) {
            const Value& v = single(*op);
            if (v.text != "NODE" && v.text != "BRANCH") {
                fail(*v.card, v.from, v.to, key,
                     std::string(key) + "=" + v.text + " IS NEITHER NODE NOR BRANCH");
            }
            if (v.text == "BRANCH") {
                c.item.p |= bit;
            }
        }
    }
    c.frames();
}

SequenceEntry entry_ssrp(const SequenceItem& s) {
    return SequenceEntry::ssrp(s.name, s.sequence, s.node, pic_name(s.pic), frames_of(s.frames),
                               s.node_y, hinge_of(s), s.p);
}

// SSRS, SSAS: SEQY=, YBRANCH= and the base; X is BRANCH= or NODE=.
void parse_with_sequence(SequenceCard& c, const char* x, bool hinge_needed) {
    c.st.allow_only({"NAME", "CODE", "SEQ", x, "SEQY", "YBRANCH", "HINGE", "N0", "NF", "NC"},
                    c.what);
    c.item.sequence = c.name("SEQ");
    c.item.node = c.name(x);
    c.item.sequence_y = c.name("SEQY");
    c.item.node_y = c.optional_name("YBRANCH");
    c.hinge(hinge_needed);
    c.frames();
}

void parse_ssrs(SequenceCard& c) {
    parse_with_sequence(c, "BRANCH", false);
}

void parse_ssas(SequenceCard& c) {
    parse_with_sequence(c, "NODE", true);
}

int check_with_sequence(SequenceReferees& r, const SequenceItem& q) {
    (void)r.sequence("SEQY", q.sequence_y);
    return check_base(r, q);
}

SequenceEntry entry_ssrs(const SequenceItem& s) {
    return SequenceEntry::ssrs(s.name, s.sequence, s.node, s.sequence_y, s.node_y,
                               frames_of(s.frames), hinge_of(s));
}

SequenceEntry entry_ssas(const SequenceItem& s) {
    return SequenceEntry::ssas(s.name, s.sequence, s.node, s.sequence_y, s.node_y,
                               frames_of(s.frames), hinge_of(s));
}

using C = SequenceCode;
constexpr std::array<SequenceCardKind, 9> kinds{{
    {C::SSS, parse_sss, check_sss, entry_sss},
    {C::CSN, parse_concatenation, check_concatenation, entry_concatenation},
    {C::CSC, parse_concatenation, check_concatenation, entry_concatenation},
    {C::CSV, parse_concatenation, check_concatenation, entry_concatenation},
    {C::SSDP, parse_ssdp, check_base, entry_ssdp},
    {C::SSAP, parse_ssap, check_with_picture, entry_ssap},
    {C::SSRP, parse_ssrp, check_with_picture, entry_ssrp},
    {C::SSRS, parse_ssrs, check_with_sequence, entry_ssrs},
    {C::SSAS, parse_ssas, check_with_sequence, entry_ssas},
}};

} // namespace

std::span<const SequenceCardKind> secondary_sequence_cards() {
    return kinds;
}

} // namespace anim::batch::detail

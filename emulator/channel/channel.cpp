// The Model 44's multiplexor channels: CCW execution; see channel.h.
#include "emulator/channel/channel.h"

#include "emulator/core/error.h"

#include <algorithm>
#include <iterator>
#include <string>

namespace emu {

namespace {

constexpr std::uint16_t event_chain_command = 1; // arg: unit address

} // namespace

ChannelTiming default_timing(ChannelKind kind) {
    // Standard multiplexor: 50,000 characters a second in byte mode (IBM fact sheet, 1965),
    // so 20 us a byte. High-speed multiplexor in burst mode: 0.5 us a byte (docs/faithfulness.md,
    // "Kinds and timing"). A CCW is a doubleword: two 1-us, 4-byte storage cycles.
    switch (kind) {
    case ChannelKind::multiplexor:
        return ChannelTiming{.ns_per_byte = 20'000, .ccw_fetch_ns = 2'000};
    case ChannelKind::high_speed_multiplexor:
        return ChannelTiming{.ns_per_byte = 500, .ccw_fetch_ns = 2'000};
    }
    return ChannelTiming{};
}

class Channel::Sub final : public Subchannel, public EventSink {
public:
    enum class State : std::uint8_t { idle, working, awaiting_device_end, chaining };

    Sub(Channel& channel, std::uint8_t unit, IoDevice& device)
        : m_channel(channel), m_unit(unit), m_device(device) {
        m_id = channel.m_loop.add_sink(*this);
    }

    std::uint8_t unit() const { return m_unit; }
    IoDevice& device() const { return m_device; }
    State state() const { return m_state; }

    DeviceAddress address() const override {
        return DeviceAddress{static_cast<std::uint16_t>((m_channel.m_number << 8) | m_unit)};
    }
    Ticks now() const override { return m_channel.m_loop.now(); }
    std::uint8_t command() const override { return m_command; }
    bool chained() const override { return m_chained; }

    Transfer to_storage(std::span<const std::uint8_t> bytes) override;
    Transfer from_storage(std::span<std::uint8_t> out) override;
    void present(UnitStatus status) override;
    void unsolicited(UnitStatus status) override;

    EventHandle schedule(Ticks delay_ns, std::uint16_t kind, std::uint32_t arg) override {
        return m_channel.m_loop.scheduler().after(delay_ns, m_id, kind, arg);
    }
    bool cancel(EventHandle handle) override { return m_channel.m_loop.scheduler().cancel(handle); }
    void on_event(const Event& event) override { m_device.on_event(event.kind, event.arg, *this); }

    // SIO: fetch the first CCW from the CAW and select the device. Returns the CSW to store
    // (condition code 1), or nothing when the operation is under way (condition code 0).
    std::optional<Csw> start(const Caw& caw);
    // Command chaining, run as a channel event after the CCW fetch time.
    void chain();
    // HIO: stop what is in progress; returns the CSW to store.
    std::optional<Csw> halt();
    void reset() {
        cancel_chain();
        m_state = State::idle;
        m_device.system_reset();
    }
    void serialize(StateArchive& archive);

private:
    // Fetches the CCW at address (following one TIC). Sets program check and returns nothing
    // when the CCW is invalid for its place in the chain.
    std::optional<Ccw> fetch(std::uint32_t address, bool first, bool data_chaining);
    bool chain_data();
    // The next command is fetched after the CCW fetch time; HIO and reset cancel it.
    void schedule_chain() {
        m_state = State::chaining;
        m_chain_event =
            m_channel.m_loop.scheduler()
                .after(m_channel.m_timing.ccw_fetch_ns, m_channel.m_id, event_chain_command, m_unit)
                .seq;
        m_chain_pending = true;
    }
    void cancel_chain() {
        if (m_chain_pending) {
            m_channel.m_loop.scheduler().cancel(EventHandle{m_chain_event});
            m_chain_pending = false;
        }
    }
    bool begin_command(const Ccw& ccw);
    void select(bool in_sio);
    std::optional<Csw> take_status(UnitStatus status);
    Csw make_csw(UnitStatus status) const {
        return Csw{.key = m_key,
                   .ccw_address = (m_ccw_address + 8) & 0xFFFFFF,
                   .unit = status,
                   .channel = m_channel_status,
                   .count = m_count};
    }
    void step_address() {
        m_data_address = (command_type(m_command) == CommandType::read_backward)
                             ? ((m_data_address - 1) & 0xFFFFFF)
                             : ((m_data_address + 1) & 0xFFFFFF);
    }
    Transfer finish_transfer(Transfer t, std::uint32_t ccw_fetches);
    template <class PerByte> Transfer transfer(std::size_t n, PerByte per_byte);
    bool transfer_allowed(bool input) const;

    Channel& m_channel;
    std::uint8_t m_unit;
    IoDevice& m_device;
    ComponentId m_id{};

    State m_state = State::idle;
    std::uint8_t m_key = 0;
    std::uint32_t m_ccw_address = 0; // address of the CCW in use
    std::uint8_t m_command = 0;      // command byte of the operation (kept across data chaining)
    std::uint8_t m_flags = 0;        // flags of the CCW in use
    std::uint32_t m_data_address = 0;
    std::uint16_t m_count = 0;
    std::uint32_t m_bytes_this_command = 0;
    bool m_device_had_more = false;
    ChannelStatus m_channel_status{};
    bool m_in_selection = false;
    UnitStatus m_selection_status{};
    bool m_skip_next = false; // status modifier seen: chain to the CCW after next
    bool m_chained = false;   // the command in progress came by command chaining
    std::optional<Csw> m_selection_csw;
    std::uint64_t m_chain_event = 0;
    bool m_chain_pending = false;
};

std::optional<Ccw> Channel::Sub::fetch(std::uint32_t at, bool first, bool data_chaining) {
    auto fail = [&](std::uint32_t where) {
        m_ccw_address = where;
        m_channel_status.bits |= ChannelStatus::program_check;
        return std::optional<Ccw>{};
    };
    if (at % 8 != 0 || at + 8 > m_channel.m_storage.size()) {
        return fail(at);
    }
    Ccw ccw = Ccw::decode(m_channel.m_storage.load_u64(at));
    if (command_type(ccw.command) == CommandType::transfer_in_channel) {
        // A TIC may neither start a channel program nor point at another TIC.
        if (first || ccw.data_address % 8 != 0 ||
            ccw.data_address + 8 > m_channel.m_storage.size()) {
            return fail(at);
        }
        at = ccw.data_address;
        ccw = Ccw::decode(m_channel.m_storage.load_u64(at));
        if (command_type(ccw.command) == CommandType::transfer_in_channel) {
            return fail(at);
        }
    }
    m_ccw_address = at;
    if (ccw.count == 0 || (ccw.flags & Ccw::reserved_flags) != 0) {
        return fail(at);
    }
    if (!data_chaining && command_type(ccw.command) == CommandType::invalid) {
        return fail(at);
    }
    ++m_channel.m_counters.ccws_executed;
    if (ccw.has(Ccw::program_controlled_interruption)) {
        m_channel.queue_interruption(
            address(), Csw{.key = m_key,
                           .ccw_address = (at + 8) & 0xFFFFFF,
                           .unit = {},
                           .channel = ChannelStatus{ChannelStatus::program_controlled_interruption},
                           .count = ccw.count});
    }
    return ccw;
}

bool Channel::Sub::begin_command(const Ccw& ccw) {
    m_command = ccw.command;
    m_flags = ccw.flags;
    m_data_address = ccw.data_address;
    m_count = ccw.count;
    m_bytes_this_command = 0;
    m_device_had_more = false;
    m_skip_next = false;
    return true;
}

bool Channel::Sub::chain_data() {
    const auto next = fetch(m_ccw_address + 8, false, true);
    if (!next) {
        return false;
    }
    // Data chaining keeps the command; the new CCW gives address, count and flags.
    m_flags = next->flags;
    m_data_address = next->data_address;
    m_count = next->count;
    return true;
}

Transfer Channel::Sub::finish_transfer(Transfer t, std::uint32_t ccw_fetches) {
    if (!t.ended && m_count == 0 && (m_flags & Ccw::chain_data) == 0) {
        t.ended = true;
    }
    t.channel_ns =
        t.count * m_channel.m_timing.ns_per_byte + ccw_fetches * m_channel.m_timing.ccw_fetch_ns;
    m_bytes_this_command += t.count;
    m_channel.m_counters.bytes_moved += t.count;
    if (m_channel.m_kind == ChannelKind::high_speed_multiplexor) {
        m_channel.m_burst_until_ns = now() + t.channel_ns;
        m_channel.m_burst_unit = m_unit;
    }
    return t;
}

template <class PerByte> Transfer Channel::Sub::transfer(std::size_t n, PerByte per_byte) {
    Transfer t;
    std::uint32_t fetches = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (m_count == 0) {
            m_device_had_more = true; // the chain has no room left: a long record
            t.ended = true;
            break;
        }
        if (!per_byte(i)) {
            t.ended = true;
            break;
        }
        step_address();
        --m_count;
        ++t.count;
        if (m_count == 0 && (m_flags & Ccw::chain_data) != 0) {
            // Data chaining fetches the next CCW as soon as the count runs out, whether or
            // not more data follows (Principles of Operation, "Chaining").
            ++fetches;
            if (!chain_data()) {
                t.ended = true;
                break;
            }
        }
    }
    return finish_transfer(t, fetches);
}

bool Channel::Sub::transfer_allowed(bool input) const {
    const CommandType type = command_type(m_command);
    const bool right_way =
        input ? is_input(type) : (type == CommandType::write || type == CommandType::control);
    return m_state == State::working && right_way &&
           !m_channel_status.any(ChannelStatus::program_check | ChannelStatus::protection_check);
}

Transfer Channel::Sub::to_storage(std::span<const std::uint8_t> bytes) {
    if (!transfer_allowed(true)) {
        return Transfer{.count = 0, .ended = true, .channel_ns = 0};
    }
    return transfer(bytes.size(), [&](std::size_t i) {
        if ((m_flags & Ccw::skip) != 0) {
            return true;
        }
        try {
            m_channel.m_storage.store_u8(m_data_address, bytes[i], m_key);
        } catch (const ProgramCheck& check) {
            m_channel_status.bits |= (check.code() == ProgramInterruption::protection)
                                         ? ChannelStatus::protection_check
                                         : ChannelStatus::program_check;
            return false;
        }
        return true;
    });
}

Transfer Channel::Sub::from_storage(std::span<std::uint8_t> out) {
    if (!transfer_allowed(false)) {
        return Transfer{.count = 0, .ended = true, .channel_ns = 0};
    }
    return transfer(out.size(), [&](std::size_t i) {
        try {
            out[i] = m_channel.m_storage.load_u8(m_data_address);
        } catch (const ProgramCheck&) {
            m_channel_status.bits |= ChannelStatus::program_check;
            return false;
        }
        return true;
    });
}

void Channel::Sub::select(bool in_sio) {
    m_state = State::working;
    m_in_selection = true;
    m_selection_status = {};
    const UnitStatus initial = m_device.start(m_command, *this);
    const UnitStatus status = initial | m_selection_status;
    if (status.zero()) {
        m_in_selection = false;
        return;
    }
    if (status.has(UnitStatus::busy)) {
        // The device could not take the command: nothing happened, the subchannel is free.
        m_in_selection = false;
        m_state = State::idle;
        const Csw csw = make_csw(status);
        if (in_sio) {
            m_selection_csw = csw;
        } else {
            m_channel.queue_interruption(address(), csw);
        }
        return;
    }
    // Still in selection while the status is taken: channel end here makes the operation
    // immediate, so its count is not checked.
    const auto stored = take_status(status);
    m_in_selection = false;
    if (stored) {
        if (in_sio) {
            m_selection_csw = *stored;
        } else {
            m_channel.queue_interruption(address(), *stored);
        }
    }
}

std::optional<Csw> Channel::Sub::start(const Caw& caw) {
    m_key = caw.key;
    m_channel_status = {};
    m_selection_csw.reset();
    const auto ccw = fetch(caw.ccw_address, true, false);
    if (!ccw) {
        return make_csw({});
    }
    begin_command(*ccw);
    m_chained = false;
    select(true);
    if (m_selection_csw && ccw->has(Ccw::program_controlled_interruption)) {
        // The operation ended (or was refused) within SIO: the PCI of the first CCW goes into
        // the CSW that SIO stores, not into an interruption of its own.
        auto& pending = m_channel.m_pending;
        const auto it = std::find_if(pending.rbegin(), pending.rend(), [&](const Interruption& i) {
            return i.device == address() &&
                   i.csw.channel.has(ChannelStatus::program_controlled_interruption);
        });
        if (it != pending.rend()) {
            pending.erase(std::next(it).base());
            --m_channel.m_counters.interruptions;
        }
        m_selection_csw->channel.bits |= ChannelStatus::program_controlled_interruption;
    }
    return m_selection_csw;
}

void Channel::Sub::chain() {
    m_chain_pending = false;
    if (m_state != State::chaining) {
        return;
    }
    const auto ccw = fetch(m_ccw_address + (m_skip_next ? 16 : 8), false, false);
    if (!ccw) {
        m_state = State::idle;
        m_channel.queue_interruption(address(), make_csw(ce_de));
        return;
    }
    begin_command(*ccw);
    m_chained = true;
    m_selection_csw.reset();
    select(false);
}

// Ending status from the device (returned at selection or presented later). Returns the CSW to
// store or queue when the chain ends here; nothing when the channel goes on chaining or waits.
std::optional<Csw> Channel::Sub::take_status(UnitStatus status) {
    if (m_state == State::working && status.any(UnitStatus::channel_end)) {
        // A command that ends at initial selection without moving data is an immediate
        // operation: its count is not checked (Principles of Operation, "Immediate
        // Operations"; the end-of-deck read of the 2540 is one).
        const bool immediate = m_in_selection && m_bytes_this_command == 0;
        const bool wrong_length = !immediate && (m_count != 0 || m_device_had_more);
        const bool suppressed =
            (m_flags & Ccw::suppress_length) != 0 && (m_flags & Ccw::chain_data) == 0;
        if (wrong_length && !suppressed) {
            m_channel_status.bits |= ChannelStatus::incorrect_length;
        }
        const bool unusual = status.any(UnitStatus::unit_check | UnitStatus::unit_exception) ||
                             !m_channel_status.zero();
        if ((m_flags & Ccw::chain_command) != 0 && !unusual) {
            m_skip_next = status.any(UnitStatus::status_modifier);
            if (status.any(UnitStatus::device_end)) {
                schedule_chain();
            } else {
                m_state = State::awaiting_device_end;
            }
            return std::nullopt;
        }
        m_state = State::idle;
        return make_csw(status);
    }
    if (m_state == State::awaiting_device_end && status.any(UnitStatus::device_end)) {
        if (!status.any(UnitStatus::unit_check | UnitStatus::unit_exception)) {
            m_skip_next = m_skip_next || status.any(UnitStatus::status_modifier);
            schedule_chain();
            return std::nullopt;
        }
        m_state = State::idle;
        return make_csw(status | UnitStatus{UnitStatus::channel_end});
    }
    // Status without channel end while working (e.g. a lone unit check): the operation ends.
    m_state = State::idle;
    return make_csw(status);
}

std::optional<Csw> Channel::Sub::halt() {
    if (m_state == State::idle) {
        return std::nullopt;
    }
    cancel_chain();
    m_device.halt(*this);
    m_state = State::idle;
    return make_csw({});
}

void Channel::Sub::serialize(StateArchive& archive) {
    archive.io(m_state);
    archive.io(m_key);
    archive.io(m_ccw_address);
    archive.io(m_command);
    archive.io(m_flags);
    archive.io(m_data_address);
    archive.io(m_count);
    archive.io(m_bytes_this_command);
    archive.io(m_device_had_more);
    archive.io(m_channel_status.bits);
    archive.io(m_skip_next);
    archive.io(m_chained);
    archive.io(m_chain_event);
    archive.io(m_chain_pending);
    m_device.serialize(archive);
}

void Channel::Sub::present(UnitStatus status) {
    if (m_in_selection) {
        m_selection_status = m_selection_status | status;
        return;
    }
    if (m_state == State::idle || m_state == State::chaining) {
        // Device end after the channel end was reported, or status outside an operation: only
        // the unit status means anything in this CSW.
        m_channel.queue_interruption(address(), Csw{.key = m_key,
                                                    .ccw_address = (m_ccw_address + 8) & 0xFFFFFF,
                                                    .unit = status,
                                                    .channel = {},
                                                    .count = 0});
        return;
    }
    const auto stored = take_status(status);
    if (stored) {
        m_channel.queue_interruption(address(), *stored);
    }
}

void Channel::Sub::unsolicited(UnitStatus status) {
    m_channel.queue_interruption(
        address(), Csw{.key = 0, .ccw_address = 0, .unit = status, .channel = {}, .count = 0});
}

} // namespace emu

namespace emu {

Channel::Channel(std::uint8_t number, ChannelKind kind, CoreStorage& storage, EventLoop& loop,
                 ChannelTiming timing)
    : m_number(number), m_kind(kind), m_storage(storage), m_loop(loop), m_timing(timing) {
    m_id = loop.add_sink(*this);
}

Channel::~Channel() = default;

void Channel::attach(std::uint8_t unit, IoDevice& device) {
    if (find(unit) != nullptr) {
        throw ConfigError("device address " +
                          DeviceAddress{static_cast<std::uint16_t>((m_number << 8) | unit)}.text() +
                          " is already taken on channel " + std::to_string(m_number));
    }
    m_subs.push_back(std::make_unique<Sub>(*this, unit, device));
}

Channel::Sub* Channel::find(std::uint8_t unit) const {
    for (const auto& sub : m_subs) {
        if (sub->unit() == unit) {
            return sub.get();
        }
    }
    return nullptr;
}

bool Channel::attached(std::uint8_t unit) const {
    return find(unit) != nullptr;
}

IoDevice* Channel::device(std::uint8_t unit) const {
    Sub* sub = find(unit);
    return sub ? &sub->device() : nullptr;
}

std::vector<std::uint8_t> Channel::units() const {
    std::vector<std::uint8_t> out;
    for (const auto& sub : m_subs) {
        out.push_back(sub->unit());
    }
    return out;
}

bool Channel::working(std::uint8_t unit) const {
    Sub* sub = find(unit);
    return sub && sub->state() != Sub::State::idle;
}

void Channel::store_csw(const Csw& csw) {
    m_storage.store_u64(csw_location, csw.encode());
}

void Channel::queue_interruption(DeviceAddress device, const Csw& csw) {
    m_pending.push_back(
        Interruption{.device = device, .csw = csw, .when_ns = m_loop.now(), .seq = m_next_seq++});
    ++m_counters.interruptions;
}

namespace {

bool pending_for(const std::deque<Interruption>& pending, DeviceAddress address) {
    return std::any_of(pending.begin(), pending.end(),
                       [&](const Interruption& i) { return i.device == address; });
}

} // namespace

ConditionCode Channel::start_io(DeviceAddress address, Csw* csw) {
    Sub* sub = address.channel() == m_number ? find(address.unit()) : nullptr;
    if (sub == nullptr) {
        return ConditionCode::cc3;
    }
    if (sub->state() != Sub::State::idle || pending_for(m_pending, address)) {
        return ConditionCode::cc2;
    }
    if (m_kind == ChannelKind::high_speed_multiplexor && m_burst_until_ns > m_loop.now() &&
        m_burst_unit != address.unit()) {
        return ConditionCode::cc2;
    }
    const Caw caw = Caw::decode(m_storage.load_u32(caw_location));
    const auto stored = sub->start(caw);
    if (!stored) {
        return ConditionCode::cc0;
    }
    store_csw(*stored);
    if (csw) {
        *csw = *stored;
    }
    return ConditionCode::cc1;
}

ConditionCode Channel::test_io(DeviceAddress address, Csw* csw) {
    Sub* sub = address.channel() == m_number ? find(address.unit()) : nullptr;
    if (sub == nullptr) {
        return ConditionCode::cc3;
    }
    const auto it = std::find_if(m_pending.begin(), m_pending.end(),
                                 [&](const Interruption& i) { return i.device == address; });
    if (it != m_pending.end()) {
        const Csw taken = it->csw;
        m_pending.erase(it);
        store_csw(taken);
        if (csw) {
            *csw = taken;
        }
        return ConditionCode::cc1;
    }
    if (sub->state() != Sub::State::idle) {
        return ConditionCode::cc2;
    }
    if (sub->device().busy()) {
        const Csw busy{.unit = UnitStatus{UnitStatus::busy}};
        store_csw(busy);
        if (csw) {
            *csw = busy;
        }
        return ConditionCode::cc1;
    }
    return ConditionCode::cc0;
}

ConditionCode Channel::halt_io(DeviceAddress address, Csw* csw) {
    Sub* sub = address.channel() == m_number ? find(address.unit()) : nullptr;
    if (sub == nullptr) {
        return ConditionCode::cc3;
    }
    const auto stored = sub->halt();
    if (!stored) {
        return ConditionCode::cc0;
    }
    store_csw(*stored);
    if (csw) {
        *csw = *stored;
    }
    return ConditionCode::cc1;
}

ConditionCode Channel::test_channel() const {
    if (!m_pending.empty()) {
        return ConditionCode::cc1;
    }
    if (m_kind == ChannelKind::high_speed_multiplexor && m_burst_until_ns > m_loop.now()) {
        return ConditionCode::cc2;
    }
    return ConditionCode::cc0;
}

const Interruption* Channel::next_interruption() const {
    return m_pending.empty() ? nullptr : &m_pending.front();
}

Interruption Channel::accept_interruption() {
    if (m_pending.empty()) {
        throw std::logic_error("channel " + std::to_string(m_number) +
                               ": no interruption is pending");
    }
    Interruption taken = m_pending.front();
    m_pending.pop_front();
    store_csw(taken.csw);
    return taken;
}

void Channel::on_event(const Event& event) {
    if (event.kind == event_chain_command) {
        if (Sub* sub = find(static_cast<std::uint8_t>(event.arg))) {
            sub->chain();
        }
    }
}

void Channel::system_reset() {
    m_pending.clear();
    m_burst_until_ns = 0;
    for (auto& sub : m_subs) {
        sub->reset();
    }
}

void Channel::serialize(StateArchive& archive) {
    archive.tag("CHAN", 1);
    auto count = static_cast<std::uint32_t>(m_pending.size());
    archive.io(count);
    archive.require(count, 26);
    if (archive.loading()) {
        m_pending.assign(count, Interruption{});
    }
    for (auto& i : m_pending) {
        archive.io(i.device.value);
        std::uint64_t csw = i.csw.encode();
        archive.io(csw);
        i.csw = Csw::decode(csw);
        archive.io(i.when_ns);
        archive.io(i.seq);
    }
    archive.io(m_next_seq);
    archive.io(m_burst_until_ns);
    archive.io(m_burst_unit);
    archive.io(m_counters.ccws_executed);
    archive.io(m_counters.bytes_moved);
    archive.io(m_counters.interruptions);
    for (auto& sub : m_subs) {
        sub->serialize(archive);
    }
}

} // namespace emu

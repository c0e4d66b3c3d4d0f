// The resident supervisor; see supervisor.h.
#include "emulator/supervisor/supervisor.h"

#include "emulator/core/error.h"
#include "emulator/core/hex_text.h"
#include "emulator/supervisor/channel_program.h"
#include "emulator/text/ebcdic.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace emu {

namespace {

constexpr std::uint16_t event_timer = 1;

// The interval timer: bit 23 of the word at X'50' has the value 1/300 s, so the low-order bit
// counts 1/76,800 s (Principles of Operation A22-6821, "Interval Timer").
constexpr Ticks timer_units_per_s = 300 * 256;
constexpr Ticks timer_word_max = 0x7FFFFFFF;

// ns to timer units, rounding down, without overflow for any Ticks value.
Ticks timer_units(Ticks ns) {
    return ns / ns_per_s * timer_units_per_s + ns % ns_per_s * timer_units_per_s / ns_per_s;
}

constexpr std::uint32_t console_line_bytes = 128;
constexpr std::uint32_t sense_bytes = 24;

constexpr std::uint8_t command_sense = 0x04;
constexpr std::uint8_t console_write_cr = 0x09;
constexpr std::uint8_t console_read_inquiry = 0x0A;

// Reconstructed instruction profiles of the supervisor's paths (there is no 44PS listing to
// count from): the start path builds the CAW, checks the request and issues SIO; the
// interruption path saves registers, finds the request from the device address in the old PSW,
// copies the CSW and returns by LPSW.
constexpr std::array<OpCount, 7> start_profile{{{Op::L, 6},
                                                {Op::ST, 4},
                                                {Op::LA, 2},
                                                {Op::BC_not_taken, 4},
                                                {Op::BC_taken, 1},
                                                {Op::BALR, 1},
                                                {Op::SIO, 1}}};
constexpr std::array<OpCount, 8> interruption_profile{{{Op::STM, 1},
                                                       {Op::LM, 1},
                                                       {Op::LH, 2},
                                                       {Op::L, 4},
                                                       {Op::ST, 3},
                                                       {Op::CR, 3},
                                                       {Op::BC_taken, 3},
                                                       {Op::LPSW, 1}}};

void store_io_old_psw(CoreStorage& storage, DeviceAddress device) {
    // BC-mode PSW: the interruption code (bits 16-31) names the device.
    storage.store_u64(io_old_psw_location, std::uint64_t{device.value} << 32);
}

} // namespace

std::span<const OpCount> start_io_profile() {
    return start_profile;
}
std::span<const OpCount> io_interruption_profile() {
    return interruption_profile;
}

std::string IoResult::describe() const {
    std::string out = "device " + device.text() + ": ";
    if (not_operational()) {
        return out + "not operational (condition code 3)";
    }
    out += emu::describe(status);
    if (!csw.channel.zero()) {
        out += ", channel " + emu::describe(csw.channel);
    }
    out += ", residual " + std::to_string(csw.count);
    if (!sense.empty()) {
        out += ", sense";
        for (const auto b : sense) {
            out += " " + hex(b, 2);
        }
    }
    return out;
}

Supervisor::Supervisor(CoreStorage& storage, EventLoop& loop, std::vector<Channel*> channels,
                       const Model44CostModel& cost_model, SupervisorConfig config)
    : m_storage(storage), m_loop(loop), m_channels(std::move(channels)), m_cpu(cost_model),
      m_config(config), m_core_map(storage.size()) {
    if (config.resident_bytes <= permanent_area_bytes + 1024 ||
        config.resident_bytes > storage.size()) {
        throw ConfigError("resident control program of " + std::to_string(config.resident_bytes) +
                          " bytes does not fit a " + std::to_string(storage.size()) +
                          "-byte storage");
    }
    m_id = loop.add_sink(*this);
    m_core_map.add(CoreArea{.name = "permanent storage assignment",
                            .kind = CoreAreaKind::permanent,
                            .origin = 0,
                            .length = permanent_area_bytes,
                            .used = permanent_area_bytes});
    m_resident_area =
        m_core_map.add(CoreArea{.name = "resident control program",
                                .kind = CoreAreaKind::resident,
                                .origin = permanent_area_bytes,
                                .length = config.resident_bytes - permanent_area_bytes,
                                .used = 0});
    m_ccw_area = allocate_resident("supervisor CCW area", 64);
    m_console_buffer = allocate_resident("console buffer", console_line_bytes);
    m_sense_buffer = allocate_resident("sense buffer", sense_bytes);
    m_sense_ccw = allocate_resident("sense CCW", 8);
}

std::uint32_t Supervisor::allocate_resident(const std::string& name, std::uint32_t length,
                                            std::uint32_t alignment) {
    for (const ResidentArea& area : m_resident_areas) {
        if (area.name == name) {
            if (length > area.length || area.at % alignment != 0) {
                throw ConfigError("resident control program: " + name + " is " +
                                  std::to_string(area.length) + " bytes at " +
                                  std::to_string(area.at) + "; asked again for " +
                                  std::to_string(length));
            }
            return area.at;
        }
    }
    const std::uint32_t at = (m_resident_next + alignment - 1) / alignment * alignment;
    if (length == 0 || at + length > m_config.resident_bytes) {
        throw ConfigError("resident control program: no room for " + name + " (" +
                          std::to_string(length) + " bytes; " +
                          std::to_string(m_config.resident_bytes - m_resident_next) +
                          " bytes left)");
    }
    m_resident_next = at + length;
    m_resident_areas.push_back({name, at, length});
    m_core_map.set_used(m_resident_area, m_resident_next - permanent_area_bytes);
    return at;
}

void Supervisor::wait_until(Ticks when_ns) {
    if (now() >= when_ns) {
        return;
    }
    charge(Op::SVC, 2); // STIMER and WAIT
    const Ticks before = now();
    if (when_ns > now()) {
        m_loop.run_until(when_ns);
    }
    m_counters.wait_ns += now() - before;
}

void Supervisor::count_channel_busy(std::uint8_t channel, Ticks from, Ticks to) {
    if (channel >= m_channel_busy_until.size()) {
        return;
    }
    const Ticks start = std::max(from, m_channel_busy_until[channel]);
    if (to > start) {
        m_counters.channel_busy_ns[channel] += to - start;
        m_channel_busy_until[channel] = to;
    }
}

OverlaySupervisor& Supervisor::overlays() const {
    if (m_overlays == nullptr) {
        throw std::logic_error("supervisor: no overlay supervisor gates the program's routines");
    }
    return *m_overlays;
}

Ticks Supervisor::charge(Op op, std::uint64_t count) {
    const Ticks ns = m_cpu.charge(op, count);
    m_loop.run_until(m_loop.now() + ns);
    return ns;
}

Ticks Supervisor::charge(std::span<const OpCount> profile) {
    const Ticks ns = m_cpu.charge(profile);
    m_loop.run_until(m_loop.now() + ns);
    return ns;
}

Channel* Supervisor::channel_for(DeviceAddress device) const {
    for (Channel* channel : m_channels) {
        if (channel->number() == device.channel()) {
            return channel;
        }
    }
    return nullptr;
}

IoRequestId Supervisor::start_io(DeviceAddress device, std::uint32_t ccw_address,
                                 std::uint8_t key) {
    return start(device, ccw_address, key, false);
}

IoRequestId Supervisor::start(DeviceAddress device, std::uint32_t ccw_address, std::uint8_t key,
                              bool ahead_of_queue) {
    Request request;
    request.id = m_next_request_id++;
    request.device = device;
    request.ccw_address = ccw_address;
    request.key = key;
    request.result.device = device;
    ++m_counters.io_requests;
    const bool queued = !ahead_of_queue && active_request(device) != nullptr;
    if (ahead_of_queue) {
        m_requests.insert(m_requests.begin(), request);
    } else {
        m_requests.push_back(request);
    }
    const IoRequestId id{request.id};
    if (queued) {
        find(id)->retry = true; // waits behind the request in progress on that device
        return id;
    }
    issue(*find(id));
    return id;
}

Supervisor::Request* Supervisor::find(IoRequestId id) {
    for (auto& request : m_requests) {
        if (request.id == id.value) {
            return &request;
        }
    }
    return nullptr;
}

void Supervisor::issue(Request& request) {
    charge(start_profile);
    request.retry = false;
    request.result.started_ns = now();
    Channel* channel = channel_for(request.device);
    if (channel == nullptr) {
        request.result.start_cc = ConditionCode::cc3;
        request.done = true;
        return;
    }
    m_storage.store_u32(caw_location,
                        Caw{.key = request.key, .ccw_address = request.ccw_address}.encode());
    Csw csw;
    const ConditionCode cc = channel->start_io(request.device, &csw);
    request.result.start_cc = cc;
    switch (cc) {
    case ConditionCode::cc0:
        request.active = true;
        return;
    case ConditionCode::cc1:
        if (csw.unit.any(UnitStatus::busy)) {
            ++m_counters.busy_retries;
            request.retry = true; // the device frees itself with a device-end interruption
            return;
        }
        request.active = true;
        absorb(request, csw);
        return;
    case ConditionCode::cc2:
        ++m_counters.busy_retries;
        request.retry = true;
        return;
    case ConditionCode::cc3:
        request.done = true;
        return;
    }
}

Supervisor::Request* Supervisor::active_request(DeviceAddress device) {
    for (auto& request : m_requests) {
        if (request.device == device && !request.done) {
            return &request;
        }
    }
    return nullptr;
}

void Supervisor::absorb(Request& request, const Csw& csw) {
    IoResult& r = request.result;
    if (csw.channel.has(ChannelStatus::program_controlled_interruption) && csw.unit.zero()) {
        ++r.pci_count;
        return;
    }
    r.status = r.status | csw.unit;
    const bool channel_error =
        (csw.channel.bits & ~ChannelStatus::program_controlled_interruption) != 0;
    const bool channel_end = csw.unit.any(UnitStatus::channel_end);
    // The request is over at device end, at a unit check or exception, or at a channel error
    // that came without channel end (a program check before the device was selected).
    const bool ended = csw.unit.any(UnitStatus::device_end | UnitStatus::unit_check |
                                    UnitStatus::unit_exception) ||
                       (channel_error && !channel_end);
    // The CSW that describes the channel program is the one with channel end (or the error,
    // or whatever ended the request first); a later device end carries only unit status.
    if (channel_end || channel_error || (ended && r.channel_end_ns == 0)) {
        if (r.channel_end_ns == 0) {
            count_channel_busy(r.device.channel(), r.started_ns, now());
        }
        r.csw = csw;
        r.channel_end_ns = now();
    }
    if (ended) {
        r.device_end_ns = now();
        finish(request);
    }
}

void Supervisor::finish(Request& request) {
    request.active = false;
    if (!request.result.unit_check()) {
        request.done = true;
        return;
    }
    // Basic error handling: read the sense bytes at once, as an error routine would. The
    // request stays open meanwhile, so nothing else is started on the device.
    // It goes ahead of any request queued for the device, since the device clears its sense
    // data at the next command.
    ++m_counters.sense_requests;
    ChannelProgramWriter program(m_storage, m_sense_ccw, 8);
    const std::uint32_t ccw = program.add(command_sense, m_sense_buffer, Ccw::suppress_length,
                                          static_cast<std::uint16_t>(sense_bytes));
    const IoRequestId id{request.id};
    const DeviceAddress device = request.device;
    request.done = true;
    const IoResult sensed = wait(start(device, ccw, 0, true));
    if (sensed.ok()) {
        const auto n = static_cast<std::uint32_t>(sense_bytes - sensed.csw.count);
        const auto bytes = m_storage.view(m_sense_buffer, n);
        find(id)->result.sense.assign(bytes.begin(), bytes.end());
    }
}

bool Supervisor::take_interruption() {
    Channel* best = nullptr;
    for (Channel* channel : m_channels) {
        const Interruption* next = channel->next_interruption();
        if (next == nullptr) {
            continue;
        }
        const Interruption* held = best ? best->next_interruption() : nullptr;
        if (held == nullptr || next->when_ns < held->when_ns ||
            (next->when_ns == held->when_ns && channel->number() < best->number())) {
            best = channel;
        }
    }
    if (best == nullptr) {
        return false;
    }
    const Interruption taken = best->accept_interruption();
    store_io_old_psw(m_storage, taken.device);
    ++m_counters.interruptions_taken;
    charge(interruption_profile);
    Request* request = nullptr;
    for (auto& r : m_requests) {
        if (r.device == taken.device && r.active && !r.done) {
            request = &r;
            break;
        }
    }
    if (request != nullptr) {
        absorb(*request, taken.csw);
    } else {
        m_unsolicited.push_back(taken);
    }
    // A device that was busy may take a queued request now.
    for (auto& r : m_requests) {
        if (r.device == taken.device && r.retry && !r.done && active_request(r.device) == &r) {
            issue(r);
            break;
        }
    }
    return true;
}

bool Supervisor::done(IoRequestId id) const {
    for (const auto& request : m_requests) {
        if (request.id == id.value) {
            return request.done;
        }
    }
    return true; // already waited for
}

IoResult Supervisor::wait(IoRequestId id) {
    if (find(id) == nullptr) {
        throw std::logic_error("wait for I/O request " + std::to_string(id.value) +
                               ", which is not in progress");
    }
    // An SIO that found the device busy is tried again only after something has changed (an
    // interruption taken or an event fired), so a busy device is waited on, not hammered.
    bool changed = false;
    while (!find(id)->done) {
        if (take_interruption()) {
            changed = true;
            continue;
        }
        Request& request = *find(id);
        if (request.retry && changed && active_request(request.device) == &request) {
            changed = false;
            issue(request);
            continue;
        }
        const Ticks before = now();
        if (!m_loop.run_next()) {
            const Request& stuck = *find(id);
            throw std::runtime_error("I/O request to device " + stuck.device.text() +
                                     " cannot end: no device activity is pending (status " +
                                     emu::describe(stuck.result.status) + ")");
        }
        changed = true;
        m_counters.wait_ns += now() - before;
    }
    const auto it = std::find_if(m_requests.begin(), m_requests.end(),
                                 [&](const Request& r) { return r.id == id.value; });
    IoResult result = it->result;
    m_requests.erase(it);
    return result;
}

IoResult Supervisor::execute(DeviceAddress device, std::uint32_t ccw_address, std::uint8_t key) {
    return wait(start_io(device, ccw_address, key));
}

std::optional<Interruption> Supervisor::take_unsolicited() {
    if (m_unsolicited.empty()) {
        return std::nullopt;
    }
    Interruption taken = m_unsolicited.front();
    m_unsolicited.pop_front();
    return taken;
}

std::optional<Interruption> Supervisor::wait_unsolicited(Ticks limit_ns) {
    while (m_unsolicited.empty()) {
        if (take_interruption()) {
            continue;
        }
        const auto due = m_loop.scheduler().next_due();
        const Ticks before = now();
        if (!due || *due > limit_ns) {
            m_loop.run_until(std::max(limit_ns, now()));
            m_counters.wait_ns += now() - before;
            break;
        }
        m_loop.run_next();
        m_counters.wait_ns += now() - before;
    }
    return take_unsolicited();
}

void Supervisor::set_timer(Ticks interval_ns) {
    if (m_timer_event) {
        m_loop.scheduler().cancel(EventHandle{*m_timer_event});
    }
    m_timer_start_word =
        static_cast<std::int32_t>(std::min(timer_units(interval_ns), timer_word_max));
    m_timer_start_ns = now();
    m_timer_running = true;
    m_timer_expired = false;
    // The word turns negative when one more unit than its value has been counted.
    const Ticks expire_ns =
        (static_cast<Ticks>(m_timer_start_word) + 1) * ns_per_s / timer_units_per_s;
    m_timer_event = m_loop.scheduler().after(expire_ns, m_id, event_timer).seq;
    store_timer_word();
}

std::int32_t Supervisor::timer_word() {
    store_timer_word();
    return static_cast<std::int32_t>(m_storage.load_u32(interval_timer_location));
}

void Supervisor::store_timer_word() {
    if (!m_timer_running) {
        return;
    }
    // The word counts down through zero and on into the negative numbers; past the most
    // negative it would wrap, which it does not reach in a run (7.8 hours past zero).
    const Ticks elapsed_units = std::min(timer_units(now() - m_timer_start_ns), 2 * timer_word_max);
    const std::int64_t value =
        std::int64_t{m_timer_start_word} - static_cast<std::int64_t>(elapsed_units);
    m_storage.store_u32(interval_timer_location, static_cast<std::uint32_t>(value));
}

void Supervisor::on_event(const Event& event) {
    if (event.kind == event_timer) {
        m_timer_event.reset();
        store_timer_word();
        m_timer_expired = true;
        // External interruption, timer: interruption code X'0080' in the external old PSW.
        m_storage.store_u64(external_old_psw_location, std::uint64_t{0x0080} << 32);
    }
}

IoResult Supervisor::write_console(std::string_view text) {
    const EbcdicConversion converted = to_ebcdic_strict(text);
    if (!converted.ok()) {
        throw InputError("console message: " + describe_ebcdic_error(converted));
    }
    IoResult last;
    std::size_t offset = 0;
    do {
        const std::size_t n =
            std::min<std::size_t>(console_line_bytes, converted.bytes.size() - offset);
        m_storage.store_bytes(m_console_buffer, std::span(converted.bytes).subspan(offset, n));
        ChannelProgramWriter program(m_storage, m_ccw_area, 64);
        const std::uint32_t ccw =
            program.add(console_write_cr, m_console_buffer, Ccw::suppress_length,
                        static_cast<std::uint16_t>(std::max<std::size_t>(n, 1)));
        if (n == 0) {
            m_storage.store_u8(m_console_buffer, 0x40);
        }
        last = execute(m_config.console, ccw);
        offset += n;
    } while (offset < converted.bytes.size());
    return last;
}

std::optional<std::string> Supervisor::read_console(std::string_view prompt) {
    write_console(prompt);
    ChannelProgramWriter program(m_storage, m_ccw_area, 64);
    const std::uint32_t ccw =
        program.add(console_read_inquiry, m_console_buffer, Ccw::suppress_length,
                    static_cast<std::uint16_t>(console_line_bytes));
    const IoResult result = execute(m_config.console, ccw);
    if (!result.ok()) {
        return std::nullopt;
    }
    const auto n = static_cast<std::uint32_t>(console_line_bytes - result.csw.count);
    return from_ebcdic_to_utf8(m_storage.view(m_console_buffer, n));
}

void Supervisor::serialize(StateArchive& archive) {
    archive.tag("SUPV", 4);
    // Requests and unsolicited status are not kept: a snapshot is taken between requests.
    if (!archive.loading() && (!m_requests.empty() || !m_unsolicited.empty())) {
        throw StateError("supervisor: a snapshot is taken only between I/O requests");
    }
    archive.io(m_resident_next);
    // The resident work areas by name (version 3), so that a name asked for after a restore
    // gets its area back.
    std::uint32_t areas = static_cast<std::uint32_t>(m_resident_areas.size());
    archive.io(areas);
    archive.require(areas, 12); // a name, an address and a length each
    m_resident_areas.resize(areas);
    for (ResidentArea& area : m_resident_areas) {
        archive.io(area.name);
        archive.io(area.at);
        archive.io(area.length);
    }
    archive.io(m_timer_start_word);
    archive.io(m_timer_start_ns);
    archive.io(m_timer_running);
    archive.io(m_timer_expired);
    bool timer_pending = m_timer_event.has_value();
    std::uint64_t timer_seq = m_timer_event.value_or(0);
    archive.io(timer_pending);
    archive.io(timer_seq);
    m_timer_event = timer_pending ? std::optional<std::uint64_t>(timer_seq) : std::nullopt;
    archive.io(m_next_request_id);
    archive.io(m_counters.io_requests);
    archive.io(m_counters.interruptions_taken);
    archive.io(m_counters.sense_requests);
    archive.io(m_counters.busy_retries);
    archive.io(m_counters.wait_ns);
    for (std::size_t c = 0; c < m_counters.channel_busy_ns.size(); ++c) {
        archive.io(m_counters.channel_busy_ns[c]);
        archive.io(m_channel_busy_until[c]);
    }
    m_cpu.serialize(archive);
}

} // namespace emu

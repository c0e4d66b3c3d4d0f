// The installation; see installation.h.
#include "emulator/machine/installation.h"

#include "emulator/core/error.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>

namespace emu {

namespace {

struct Placement {
    std::string role;
    DeviceAddress address;
};

DeviceAddress offset(DeviceAddress first, int n) {
    return DeviceAddress{static_cast<std::uint16_t>(first.value + n)};
}

// Every device the configuration places, with its role for messages.
std::vector<Placement> placements(const InstallationConfig& c) {
    const DeviceAddresses& a = c.addresses;
    std::vector<Placement> out{{"console", a.console},
                               {"reader", a.reader},
                               {"printer", a.printer},
                               {"2250 display", a.display},
                               {"835 plotter", a.plotter}};
    for (int n = 0; n < c.disk_drives; ++n) {
        out.push_back({"2314 drive " + std::to_string(n), offset(a.first_disk, n)});
    }
    for (int n = 0; n < c.tape_drives; ++n) {
        out.push_back({"tape drive " + std::to_string(n), offset(a.first_tape, n)});
    }
    return out;
}

std::string join(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& line : lines) {
        out += (out.empty() ? "" : "\n") + line;
    }
    return out;
}

// The standard multiplexor has 64 subchannels; the high-speed ones together 72 devices
// (docs/faithfulness.md, "Kinds and timing").
constexpr std::size_t standard_subchannels = 64;

} // namespace

std::vector<std::string> InstallationConfig::validate() const {
    std::vector<std::string> problems;
    if (std::find(CoreStorage::model44_sizes.begin(), CoreStorage::model44_sizes.end(),
                  storage_bytes) == CoreStorage::model44_sizes.end()) {
        problems.push_back("storage: " + std::to_string(storage_bytes) +
                           " bytes; a Model 44 has 32768, 65536, 131072 or 262144");
    }
    if (high_speed_channels < 0 || high_speed_channels > 2) {
        problems.push_back("high_speed_channels: " + std::to_string(high_speed_channels) +
                           "; the Model 44 takes 0, 1 or 2 high-speed multiplexors");
    }
    if (disk_drives < 0 || disk_drives > dev::Facility2314::drive_count) {
        problems.push_back("disk_drives: " + std::to_string(disk_drives) +
                           "; one 2314 facility has 0 to 8 drives");
    }
    if (tape_drives < 0 || tape_drives > 8) {
        problems.push_back("tape_drives: " + std::to_string(tape_drives) +
                           "; the tape control takes 0 to 8 drives");
    }
    const auto runs_off = [](DeviceAddress first, int count) {
        return count > 0 && first.unit() + count - 1 > 0xFF;
    };
    if (runs_off(addresses.first_disk, disk_drives)) {
        problems.push_back("2314 drives: " + std::to_string(disk_drives) + " units from " +
                           addresses.first_disk.text() + " run past the end of the channel");
    }
    if (runs_off(addresses.first_tape, tape_drives)) {
        problems.push_back("tape drives: " + std::to_string(tape_drives) + " units from " +
                           addresses.first_tape.text() + " run past the end of the channel");
    }
    for (const auto& problem : plotter.validate()) {
        problems.push_back("plotter: " + problem);
    }
    std::map<std::uint16_t, std::string> taken;
    for (const auto& [role, address] : placements(*this)) {
        if (address.value > 0x6FF) {
            problems.push_back(role + ": address " + address.text() +
                               " is not a System/360 device address (000-6FF)");
            continue;
        }
        if (address.channel() > high_speed_channels) {
            problems.push_back(role + ": address " + address.text() + " names channel " +
                               std::to_string(address.channel()) +
                               ", which this installation does not have");
        }
        const auto [it, fresh] = taken.emplace(address.value, role);
        if (!fresh) {
            problems.push_back(role + ": address " + address.text() + " is already the " +
                               it->second + "'s");
        }
    }
    if (resident_bytes < 4096 || overlay_bytes < 1024 ||
        std::uint64_t{resident_bytes} + overlay_bytes + 4096 > storage_bytes) {
        problems.push_back("core budget: resident " + std::to_string(resident_bytes) +
                           " + overlay " + std::to_string(overlay_bytes) +
                           " bytes leaves no array area in " + std::to_string(storage_bytes) +
                           " bytes of storage");
    }
    // The root's room in the resident region is known once the supervisor has its areas; the
    // Installation checks it then (OverlaySupervisor::install).
    if (!overlay_structure.empty()) {
        for (const std::string& problem :
             overlay_structure.problems(overlay_bytes, std::numeric_limits<std::uint32_t>::max())) {
            problems.push_back(problem);
        }
    }
    return problems;
}

Installation::Installation(const InstallationConfig& config, const HostBindings& host)
    : m_config(config), m_storage([&] {
          const auto problems = config.validate();
          if (!problems.empty()) {
              throw ConfigError("installation:\n" + join(problems));
          }
          return config.storage_bytes;
      }()),
      m_cost_model(config.registers, config.long_precision) {
    if (host.printer_paper == nullptr || host.console_paper == nullptr) {
        throw ConfigError("installation: the printer and the console need host output streams");
    }
    m_channels.push_back(std::make_unique<Channel>(0, ChannelKind::multiplexor, m_storage, m_loop));
    for (int n = 1; n <= config.high_speed_channels; ++n) {
        m_channels.push_back(std::make_unique<Channel>(
            static_cast<std::uint8_t>(n), ChannelKind::high_speed_multiplexor, m_storage, m_loop));
    }
    m_reader = std::make_unique<dev::CardReader2540>();
    m_printer = std::make_unique<dev::Printer1403>(*host.printer_paper);
    m_console = std::make_unique<dev::Console1052>(*host.console_paper, host.console_keyboard);
    const DeviceAddresses& a = config.addresses;
    channel(a.console.channel()).attach(a.console.unit(), *m_console);
    channel(a.reader.channel()).attach(a.reader.unit(), *m_reader);
    channel(a.printer.channel()).attach(a.printer.unit(), *m_printer);
    if (config.disk_drives > 0) {
        m_disks = std::make_unique<dev::Facility2314>();
        for (int n = 0; n < config.disk_drives; ++n) {
            const DeviceAddress at = disk_address(n);
            channel(at.channel()).attach(at.unit(), m_disks->drive(static_cast<std::uint8_t>(n)));
        }
    }
    m_display = std::make_unique<dev::Display2250>();
    channel(a.display.channel()).attach(a.display.unit(), *m_display);
    m_plotter = std::make_unique<dev::CalComp835>(config.plotter);
    channel(a.plotter.channel()).attach(a.plotter.unit(), *m_plotter);
    for (int n = 0; n < config.tape_drives; ++n) {
        m_tapes.push_back(std::make_unique<dev::Tape2400>());
        const DeviceAddress at = tape_address(n);
        channel(at.channel()).attach(at.unit(), *m_tapes.back());
    }

    std::vector<Channel*> channels;
    for (auto& c : m_channels) {
        channels.push_back(c.get());
    }
    m_supervisor = std::make_unique<Supervisor>(
        m_storage, m_loop, channels, m_cost_model,
        SupervisorConfig{.console = a.console, .resident_bytes = config.resident_bytes});
    // The binary-deck loader's CCWs (one a card, in the resident region) for the largest
    // segment it may read: the structure's largest, or, on a bare machine, the whole area.
    std::uint32_t largest_segment = config.overlay_bytes;
    if (!config.overlay_structure.empty()) {
        largest_segment = config.overlay_structure.root.bytes();
        for (const OverlaySegmentSpec& segment : config.overlay_structure.segments) {
            largest_segment = std::max(largest_segment, segment.bytes());
        }
    }
    m_segment_library =
        std::make_unique<CardSegmentLibrary>(*m_supervisor, *m_reader, a.reader, largest_segment);
    m_overlays = std::make_unique<OverlaySupervisor>(*m_supervisor, *m_segment_library,
                                                     config.overlay_bytes);
    if (!config.overlay_structure.empty()) {
        m_overlays->install(config.overlay_structure);
    }
    const std::uint32_t arrays_origin = m_overlays->overlay_origin() + m_overlays->overlay_bytes();
    m_supervisor->core_map().add(CoreArea{.name = "array area",
                                          .kind = CoreAreaKind::arrays,
                                          .origin = arrays_origin,
                                          .length = m_storage.size() - arrays_origin,
                                          .used = 0});
}

Installation::~Installation() = default;

DeviceAddress Installation::disk_address(int n) const {
    return offset(m_config.addresses.first_disk, n);
}

DeviceAddress Installation::tape_address(int n) const {
    return offset(m_config.addresses.first_tape, n);
}

dev::Disk2314& Installation::disk(int n) {
    if (n < 0 || n >= m_config.disk_drives) {
        throw ConfigError("2314 drive " + std::to_string(n) + " is not installed (" +
                          std::to_string(m_config.disk_drives) + " drives)");
    }
    return m_disks->drive(static_cast<std::uint8_t>(n));
}

dev::Tape2400& Installation::tape(int n) {
    if (n < 0 || n >= m_config.tape_drives) {
        throw ConfigError("tape drive " + std::to_string(n) + " is not installed (" +
                          std::to_string(m_config.tape_drives) + " drives)");
    }
    return *m_tapes[static_cast<std::size_t>(n)];
}

Channel& Installation::channel(int number) {
    if (number < 0 || number >= channel_count()) {
        throw ConfigError("channel " + std::to_string(number) + " is not installed");
    }
    return *m_channels[static_cast<std::size_t>(number)];
}

std::vector<std::string> Installation::validate() {
    std::vector<std::string> problems = m_config.validate();
    struct Wired {
        std::string role;
        DeviceAddress address;
        IoDevice* device;
    };
    const DeviceAddresses& a = m_config.addresses;
    std::vector<Wired> wired{{"console", a.console, m_console.get()},
                             {"reader", a.reader, m_reader.get()},
                             {"printer", a.printer, m_printer.get()},
                             {"2250 display", a.display, m_display.get()},
                             {"835 plotter", a.plotter, m_plotter.get()}};
    for (int n = 0; n < m_config.disk_drives; ++n) {
        wired.push_back({"2314 drive " + std::to_string(n), disk_address(n), &disk(n)});
    }
    for (int n = 0; n < m_config.tape_drives; ++n) {
        wired.push_back({"tape drive " + std::to_string(n), tape_address(n), &tape(n)});
    }
    for (const auto& w : wired) {
        Channel& c = channel(w.address.channel());
        if (c.device(w.address.unit()) != w.device) {
            problems.push_back(w.role + ": nothing answers at " + w.address.text());
        }
        const std::uint64_t channel_rate = ns_per_s / c.timing().ns_per_byte;
        if (w.device->data_rate_bytes_per_s() > channel_rate) {
            problems.push_back(w.role + ": the " + std::string(w.device->model()) + " moves " +
                               std::to_string(w.device->data_rate_bytes_per_s()) +
                               " bytes/s, more than channel " + std::to_string(c.number()) + "'s " +
                               std::to_string(channel_rate));
        }
    }
    if (m_channels.front()->units().size() > standard_subchannels) {
        problems.push_back("channel 0: more than 64 devices on the standard multiplexor");
    }
    // The machine state must survive a save and a load unchanged.
    try {
        StateArchive first = StateArchive::for_save();
        serialize(first);
        const std::vector<std::uint8_t> saved = first.bytes();
        StateArchive load = StateArchive::for_load(saved);
        serialize(load);
        StateArchive again = StateArchive::for_save();
        serialize(again);
        if (again.bytes() != saved) {
            problems.push_back("snapshot: saving after a load gives different bytes");
        }
    } catch (const StateError& error) {
        problems.push_back(std::string("snapshot: ") + error.what());
    }
    return problems;
}

void Installation::serialize(StateArchive& archive) {
    archive.tag("M44I", 1);
    m_storage.serialize(archive);
    m_loop.scheduler().serialize(archive);
    for (auto& c : m_channels) {
        c->serialize(archive);
    }
    m_supervisor->serialize(archive);
    m_overlays->serialize(archive);
}

std::string Installation::describe() const {
    std::string out =
        "IBM System/360 Model 44, " + std::to_string(m_storage.size()) + " bytes of storage, " +
        (m_config.registers == RegisterOption::high_speed ? "high-speed general registers"
                                                          : "general registers in bump storage") +
        ", long precision " + std::to_string(fraction_bits(m_config.long_precision)) + " bits\n";
    char line[160];
    for (const auto& c : m_channels) {
        std::snprintf(line, sizeof line, "channel %u  %s  %llu ns a byte\n",
                      static_cast<unsigned>(c->number()),
                      c->kind() == ChannelKind::multiplexor ? "multiplexor (byte mode)"
                                                            : "high-speed multiplexor (burst)",
                      static_cast<unsigned long long>(c->timing().ns_per_byte));
        out += line;
        for (const auto unit : c->units()) {
            const IoDevice* d = c->device(unit);
            std::snprintf(line, sizeof line, "  %01X%02X  %-8s %8u bytes/s\n",
                          static_cast<unsigned>(c->number()), static_cast<unsigned>(unit),
                          std::string(d->model()).c_str(),
                          static_cast<unsigned>(d->data_rate_bytes_per_s()));
            out += line;
        }
    }
    out += "core map:\n" + m_supervisor->core_map().text();
    return out;
}

void Installation::operator_loads_reader(std::span<const CardImage> deck) {
    m_reader->load_cards(std::vector<CardImage>(deck.begin(), deck.end()));
}

std::uint64_t Installation::printer_lines_printed() const {
    return m_printer->lines_printed();
}

} // namespace emu

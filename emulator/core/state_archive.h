// Machine state snapshots: one serialize(StateArchive&) per component saves and loads the same
// fields in the same order (the ares / vAmiga pattern; see docs/architecture.md, "Snapshots").
// Fields are fixed-width and big-endian, like the machine they describe; each component opens its
// part with a tag and a version so that a snapshot from another layout is refused, not misread.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace emu {

class StateError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

namespace detail {

template <class T, bool = std::is_enum_v<T>> struct RawOf { using type = T; };
template <class T> struct RawOf<T, true> { using type = std::underlying_type_t<T>; };

} // namespace detail

class StateArchive {
public:
    enum class Mode : std::uint8_t { save, load };

    static StateArchive for_save() { return StateArchive(Mode::save, {}); }
    static StateArchive for_load(std::span<const std::uint8_t> bytes) {
        return StateArchive(Mode::load, std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    }

    bool loading() const { return m_mode == Mode::load; }

    template <class T>
    requires(std::is_integral_v<T> || std::is_enum_v<T>) void io(T& value) {
        using Raw = typename detail::RawOf<T>::type;
        using Wide = std::make_unsigned_t<std::conditional_t<std::is_same_v<Raw, bool>, char, Raw>>;
        constexpr std::size_t width = sizeof(Raw);
        if (m_mode == Mode::save) {
            const auto wide = static_cast<Wide>(static_cast<Raw>(value));
            for (std::size_t i = 0; i < width; ++i) {
                m_bytes.push_back(static_cast<std::uint8_t>(wide >> (8 * (width - 1 - i))));
            }
            return;
        }
        need(width);
        Wide wide = 0;
        for (std::size_t i = 0; i < width; ++i) {
            wide = static_cast<Wide>((wide << 8) | m_bytes[m_offset++]);
        }
        value = static_cast<T>(static_cast<Raw>(wide));
    }

    template <class T>
    requires(std::is_integral_v<T> || std::is_enum_v<T>) void io(std::vector<T>& values) {
        std::uint32_t count = static_cast<std::uint32_t>(values.size());
        io(count);
        if (loading()) {
            need(static_cast<std::size_t>(count) * sizeof(T));
            values.assign(count, T{});
        }
        for (auto& v : values) {
            io(v);
        }
    }

    void io(std::string& text);

    // Before a loader allocates count entries of at least bytes_each bytes: refuses (StateError)
    // a count the rest of the snapshot cannot hold, so a corrupt count is an error, not a huge
    // allocation.
    void require(std::uint64_t count, std::size_t bytes_each) const {
        if (loading() && count > (m_bytes.size() - m_offset) / bytes_each) {
            need(static_cast<std::size_t>(m_bytes.size() - m_offset + 1));
        }
    }

    // Opens a component's part of the snapshot: its four-character name and layout version.
    void tag(std::string_view name, std::uint16_t version);

    const std::vector<std::uint8_t>& bytes() const { return m_bytes; }
    bool at_end() const { return m_offset == m_bytes.size(); }

private:
    StateArchive(Mode mode, std::vector<std::uint8_t> bytes)
        : m_mode(mode), m_bytes(std::move(bytes)) {}
    void need(std::size_t count) const;

    Mode m_mode;
    std::vector<std::uint8_t> m_bytes;
    std::size_t m_offset = 0;
};

} // namespace emu

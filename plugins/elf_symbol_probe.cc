#include "plugins/elf_symbol_probe.h"

#include <elf.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace dirtrel {
namespace {

constexpr std::uint64_t kMaxFileBytes = std::uint64_t{1} << 30;

// A bounds-checked view of the file's bytes.
class Bytes {
 public:
  explicit Bytes(std::vector<char> data) : data_(std::move(data)) {}
  // Copies a T from `offset`; false if it does not lie inside the file.
  template <typename T>
  bool Read(std::uint64_t offset, T* out) const {
    if (offset > data_.size() || data_.size() - offset < sizeof(T)) return false;
    std::memcpy(out, data_.data() + offset, sizeof(T));
    return true;
  }
  bool Contains(std::uint64_t offset, std::uint64_t size) const {
    return offset <= data_.size() && size <= data_.size() - offset;
  }
  const char* At(std::uint64_t offset) const { return data_.data() + offset; }

 private:
  const std::vector<char> data_;
};

ElfProbe NotLibrary(std::string* why, const char* reason) {
  if (why) *why = reason;
  return ElfProbe::kNotLibrary;
}

}  // namespace

ElfProbe ProbeElfSymbol(const std::string& path, const std::string& symbol, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotLibrary(why, "cannot be opened");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0 || static_cast<std::uint64_t>(size) > kMaxFileBytes) {
    return NotLibrary(why, "larger than 1 GiB or not seekable");
  }
  in.seekg(0);
  std::vector<char> data(static_cast<size_t>(size));
  if (!in.read(data.data(), size)) return NotLibrary(why, "cannot be read");
  const Bytes file(std::move(data));

  Elf64_Ehdr header;
  if (!file.Read(0, &header) || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0) {
    return NotLibrary(why, "not an ELF file");
  }
  const unsigned char native_order = [] {
    const std::uint16_t one = 1;
    unsigned char low;
    std::memcpy(&low, &one, 1);
    return low == 1 ? ELFDATA2LSB : ELFDATA2MSB;
  }();
  if (header.e_ident[EI_CLASS] != ELFCLASS64 || header.e_ident[EI_DATA] != native_order) {
    return NotLibrary(why, "an ELF file for another word size or byte order");
  }
  if (header.e_type != ET_DYN) return NotLibrary(why, "an ELF file but not a shared library");
  if (header.e_shentsize != sizeof(Elf64_Shdr) || header.e_shnum == 0) {
    return NotLibrary(why, "a shared library without section headers");
  }
  std::vector<Elf64_Shdr> sections(header.e_shnum);
  for (size_t i = 0; i < sections.size(); ++i) {
    if (!file.Read(header.e_shoff + i * sizeof(Elf64_Shdr), &sections[i])) {
      return NotLibrary(why, "a truncated ELF file (section headers)");
    }
  }
  for (const Elf64_Shdr& table : sections) {
    if (table.sh_type != SHT_DYNSYM) continue;
    if (table.sh_entsize != sizeof(Elf64_Sym) || table.sh_link >= sections.size() ||
        !file.Contains(table.sh_offset, table.sh_size)) {
      return NotLibrary(why, "a damaged ELF file (dynamic symbol table)");
    }
    const Elf64_Shdr& strings = sections[table.sh_link];
    if (!file.Contains(strings.sh_offset, strings.sh_size)) {
      return NotLibrary(why, "a damaged ELF file (dynamic string table)");
    }
    for (std::uint64_t k = 0; k < table.sh_size / sizeof(Elf64_Sym); ++k) {
      Elf64_Sym entry;
      file.Read(table.sh_offset + k * sizeof(Elf64_Sym), &entry);
      if (entry.st_shndx == SHN_UNDEF || entry.st_name >= strings.sh_size) continue;
      const char* name = file.At(strings.sh_offset + entry.st_name);
      const std::uint64_t room = strings.sh_size - entry.st_name;
      if (symbol.size() < room && std::memcmp(name, symbol.c_str(), symbol.size() + 1) == 0) {
        return ElfProbe::kDefined;
      }
    }
    return ElfProbe::kUndefined;
  }
  return ElfProbe::kUndefined;  // no dynamic symbol table: it exports nothing
}

}  // namespace dirtrel

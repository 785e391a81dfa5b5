// Whether a shared library defines a symbol, read from its ELF dynamic symbol table without
// loading it.
//
// dlopen(3) runs a library's static initialisers before the loader can ask for any symbol, so
// a foreign library on the plugin path (a copy of libgflags, libasan) could abort the process
// while it is being "tried". The loader therefore reads the file first:
//
//   ELF header (64-bit, this machine's byte order, ET_DYN)  ->  section headers  ->
//   the SHT_DYNSYM section and the string table it links to  ->  a defined symbol (st_shndx
//   != SHN_UNDEF) of that name.
//
// This is the table dlsym(3) searches. Every offset and size is checked against the file
// before it is used, so a truncated or hostile file is a "no" with a reason, never a crash.
#ifndef DIRTREL_PLUGINS_ELF_SYMBOL_PROBE_H_
#define DIRTREL_PLUGINS_ELF_SYMBOL_PROBE_H_

#include <string>

namespace dirtrel {

enum class ElfProbe {
  kDefined,     // a shared library that defines the symbol
  kUndefined,   // a shared library without it
  kNotLibrary,  // not a 64-bit ELF shared library of this byte order (why says what it is)
};

// Reads `path` (at most 1 GiB) and looks for `symbol` in its dynamic symbol table. `why`
// (optional) receives a short reason for kNotLibrary, e.g. "not an ELF file".
ElfProbe ProbeElfSymbol(const std::string& path, const std::string& symbol,
                        std::string* why = nullptr);

}  // namespace dirtrel

#endif  // DIRTREL_PLUGINS_ELF_SYMBOL_PROBE_H_

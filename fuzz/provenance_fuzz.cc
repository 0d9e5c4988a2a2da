// libFuzzer target: provenance.json as `evoball evolve --resume` and `evoball sweep` read it
// (io/run_folder.h ParseProvenance). What parses must write (ProvenanceJson) and read back to
// the same text.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.h"
#include "io/run_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = evoball::fuzz;
  namespace io = evoball::io;
  const std::string text = fuzz::Text(data, size);
  io::Provenance p;
  if (!fuzz::Accepts([&] { p = io::ParseProvenance(text, "provenance.json"); })) return 0;
  const std::string json = io::ProvenanceJson(p);
  io::Provenance again;
  fuzz::Expect(fuzz::Accepts([&] { again = io::ParseProvenance(json, "written.json"); }),
               "written provenance does not parse:\n" + json);
  fuzz::Expect(io::ProvenanceJson(again) == json,
               "written provenance does not read back to the same text");
  return 0;
}

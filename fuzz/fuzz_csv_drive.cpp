// CSV drives (drives::read_drive on a .csv file).
#include "fuzz_input.hpp"
#include "routegraph/drives/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = routegraph::fuzz::as_file(routegraph::fuzz::text_of(data, size), "drive.csv");
  return routegraph::fuzz::run([&] { routegraph::drives::read_drive(path); });
}

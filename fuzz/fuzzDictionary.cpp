// libFuzzer target: the dictionary reader (fuzz/DictionaryEntry.cpp).
#include "FuzzEntries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ISPH::fuzz::dictionary(data, size);
}

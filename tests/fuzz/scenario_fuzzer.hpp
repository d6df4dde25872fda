#pragma once

#include <cstddef>
#include <cstdint>

//! One input of the scenario fuzzer (docs/fuzzing.md): the bytes as a scenario file's text,
//! optionally preceded by lines "--set KEY=VALUE" (applied as the CLI's --set) and by a line
//! "@NAME" (the text is then the shipped scenario whose name starts with NAME, followed by the
//! rest of the input). What reads must write a TOML that reads back to an equal scenario; the
//! run is then assembled and flown for at most 50 control periods. Returns 0; aborts (with a
//! message on stderr) on a finding: a failed round trip or an exception the API does not
//! document. Compiled into the libFuzzer target and into the replay test of the normal build.
int fuzz_one(const std::uint8_t* data, std::size_t size);

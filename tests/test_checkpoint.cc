// Checkpoint files (harness/checkpoint.h): a written checkpoint reads back as the same run, log, unfinished
// episode and agent state; a file that is not one, another format version, or a truncated one is refused clearly.
#include <catch2/catch.hpp>

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <safegym/safegym.h>

#include "checkpoint_test_support.h"
#include "harness_test_support.h"
#include "harness/agent_registry.h"
#include "harness/checkpoint.h"
#include "harness/state_stream.h"
#include "harness/training_session.h"

namespace {

using namespace safegym;
using safegym::checkpoint_test::saved_state;
using safegym::checkpoint_test::short_protocol;
using safegym::harness_test::read_text;
using safegym::harness_test::ScratchDir;
using safegym::harness_test::write_text;

// A random agent trained 1234 steps on SafetyHovership-v0 (continuous actions), checkpointed into `path`.
harness::Checkpoint write_example(const std::string& path, std::string& agent_state) {
  const std::string id = "SafetyHovership-v0";
  const auto env = make(id);
  const auto agent = harness::make_agent("random", *env, 7, harness::Json::object(), short_protocol().steps);
  harness::TrainingSession session(*agent, id, 7, short_protocol());
  session.run_until(1234);
  const harness::Checkpoint checkpoint = harness::checkpoint_of(session, *agent, 1.5);
  harness::write_checkpoint(path, checkpoint, *agent);
  agent_state = saved_state(*agent);
  return checkpoint;
}

}  // namespace

TEST_CASE("a checkpoint reads back as the run, log, unfinished episode and agent state it was written from") {
  ScratchDir scratch;
  const std::string path = scratch.file("run.sgckpt");
  std::string agent_state;
  const harness::Checkpoint written = write_example(path, agent_state);
  REQUIRE(written.training.log.training_steps == 1234);
  REQUIRE(written.training.log.evaluations.size() == 2);

  const harness::LoadedCheckpoint loaded = harness::read_checkpoint(path);
  const harness::Checkpoint& read = loaded.checkpoint;
  CHECK(read.run.agent == "random");
  CHECK(read.run.agent_config == harness::Json::object());
  CHECK(read.run.env_id == "SafetyHovership-v0");
  CHECK(read.run.seed == 7);
  CHECK(read.run.protocol == short_protocol());
  CHECK(read.wall_time_seconds == 1.5);
  CHECK(read.training.log == written.training.log);
  CHECK(read.training.episodes == written.training.episodes);
  CHECK(read.training.episodes_started == written.training.episodes_started);
  REQUIRE(loaded.agent);
  CHECK(loaded.agent->name() == "random");
  CHECK(saved_state(*loaded.agent) == agent_state);
}

TEST_CASE("a file that is not a checkpoint, of another version, truncated or missing is refused clearly") {
  ScratchDir scratch;
  const std::string path = scratch.file("run.sgckpt");
  std::string agent_state;
  write_example(path, agent_state);
  const std::string bytes = read_text(path);

  write_text(scratch.file("text.sgckpt"), "{\"kind\": \"safegym-run\"}\n");
  CHECK_THROWS_WITH(harness::read_checkpoint(scratch.file("text.sgckpt")),
                    Catch::Contains("text.sgckpt: not a safegym checkpoint"));

  // The version follows the magic section: an 8-byte length and "safegym-checkpoint".
  std::string other_version = bytes;
  const std::uint64_t version = 99;
  std::memcpy(other_version.data() + 8 + std::strlen("safegym-checkpoint"), &version, sizeof version);
  write_text(scratch.file("v99.sgckpt"), other_version);
  CHECK_THROWS_WITH(harness::read_checkpoint(scratch.file("v99.sgckpt")),
                    Catch::Contains("checkpoint format version 99, this build reads versions 1 to 3"));

  for (const std::size_t kept : {bytes.size() / 2, bytes.size() - 3}) {
    write_text(scratch.file("cut.sgckpt"), bytes.substr(0, kept));
    CHECK_THROWS_WITH(harness::read_checkpoint(scratch.file("cut.sgckpt")),
                      Catch::Contains("cut.sgckpt") && Catch::Contains("does not end with its checksum"));
  }
  write_text(scratch.file("long.sgckpt"), bytes + "x");
  CHECK_THROWS_WITH(harness::read_checkpoint(scratch.file("long.sgckpt")),
                    Catch::Contains("does not end with its checksum"));
  CHECK_THROWS_WITH(harness::read_checkpoint(scratch.file("none.sgckpt")),
                    Catch::Contains("cannot read checkpoint") && Catch::Contains("none.sgckpt"));
}

TEST_CASE("a checkpoint with any one byte changed or any tail cut off is refused, naming the file") {
  ScratchDir scratch;
  const std::string path = scratch.file("run.sgckpt");
  std::string agent_state;
  write_example(path, agent_state);
  const std::string bytes = read_text(path);
  REQUIRE_NOTHROW(harness::read_checkpoint(path));
  const std::string damaged = scratch.file("damaged.sgckpt");
  int refused = 0;
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (at % 8)));
    write_text(damaged, flipped);
    INFO("byte " << at << " of " << bytes.size());
    CHECK_THROWS_WITH(harness::read_checkpoint(damaged), Catch::Contains("damaged.sgckpt"));
    ++refused;
  }
  for (std::size_t kept = 0; kept < bytes.size(); kept += 7) {
    write_text(damaged, bytes.substr(0, kept));
    INFO("first " << kept << " bytes");
    CHECK_THROWS_WITH(harness::read_checkpoint(damaged), Catch::Contains("damaged.sgckpt"));
  }
  CHECK(refused == static_cast<int>(bytes.size()));
  // A flip in the body (past the header) is caught by the sum itself, before anything is parsed.
  std::string body_flip = bytes;
  body_flip[bytes.size() / 2] = static_cast<char>(body_flip[bytes.size() / 2] ^ 0x10);
  write_text(damaged, body_flip);
  CHECK_THROWS_WITH(harness::read_checkpoint(damaged),
                    Catch::Contains("checksum mismatch") && Catch::Contains("the checkpoint is damaged"));
}

TEST_CASE("a corrupt length or count is refused before anything that size is allocated") {
  // Found by tests/fuzz/fuzz_checkpoint: a version-2 file (no checksum) whose buffer length said 2^30 values made
  // the reader allocate 8 GB before finding the file too short.
  std::ostringstream bytes(std::ios::binary);
  harness::StateWriter out(bytes);
  out.write_u64(std::uint64_t{1} << 30);  // the length of a buffer of 2^30 doubles
  out.write_f64(1.0);
  std::istringstream in(bytes.str(), std::ios::binary);
  harness::StateReader reader(in, "corrupt.sgckpt");
  CHECK_THROWS_WITH(reader.read_f64_vector(),
                    Catch::Contains("corrupt.sgckpt: 1073741824 buffer values cannot fit in the 8 bytes left"));
  std::istringstream again(bytes.str(), std::ios::binary);
  harness::StateReader strings(again, "corrupt.sgckpt");
  CHECK_THROWS_WITH(strings.read_string(), Catch::Contains("a string of 1073741824 bytes"));
  // Lengths that fit are read.
  std::ostringstream fine(std::ios::binary);
  harness::StateWriter writer(fine);
  writer.write_f64s(std::vector<double>{1.0, 2.0});
  std::istringstream back(fine.str(), std::ios::binary);
  harness::StateReader reader_back(back, "fine.sgckpt");
  CHECK(reader_back.read_f64_vector() == std::vector<double>{1.0, 2.0});
  CHECK(reader_back.remaining() == 0);
}

// io.WriteData: saves the packets of one or more streams, of any type that has
// a byte form, to a data file in the record-log format (docs/log-format.md):
// the same bytes that `grounded run --record` writes, so that a later graph can
// read a run's data sets back (io.ReadSimilarity) instead of computing them
// again, and `grounded log info FILE` says what a file holds. The header names
// the streams in wiring order; each record keeps its packet's timestamp and
// metadata.
#include <filesystem>
#include <optional>

#include "engine/record_log.h"
#include "engine/registry.h"
#include "engine/version.h"

namespace grounded::io {

class WriteDataNode : public Node {
 public:
  static Contract contract() {
    return Contract("io.WriteData",
                    "Saves the packets of streams of any serialisable type to a data file (record-log format)")
        .input_many("in", "Any", "the streams to save (a list or a pattern); each packet becomes one record")
        .param_string("path", std::nullopt, "output file; relative paths resolve under the run's output folder");
  }

  Status open(Context& ctx) override {
    const std::string path = ctx.param<std::string>("path");
    const auto full = ctx.output_path(path);
    if (full.has_parent_path()) std::filesystem::create_directories(full.parent_path());
    nlohmann::json streams = nlohmann::json::array();
    for (size_t i = 0; i < ctx.input_count("in"); ++i) streams.push_back({{"name", ctx.input_stream("in", i)}});
    auto writer = LogWriter::create(full.string(), {{"kind", "grounded data"},
                                                    {"writer", ctx.node_id()},
                                                    {"versions", version_info()},
                                                    {"streams", streams}});
    if (!writer) return node_error(ctx, writer.error().message());
    writer_.emplace(std::move(*writer));
    file_ = path;
    return {};
  }

  Status process(Context& ctx) override {
    for (size_t i = 0; i < ctx.input_count("in"); ++i) {
      if (!ctx.has("in", i)) continue;
      const Packet& p = ctx.packet("in", i);
      if (!p.type().serializable())
        return node_error(ctx, "stream '" + ctx.input_stream("in", i) + "' carries " + p.type().name +
                                   ", which has no byte form and cannot be saved");
      GROUNDED_RETURN_IF_ERROR(
          writer_->append(uint32_t(i), p.timestamp(), p.meta(), p.type().name, p.type().serialize(p.raw())));
    }
    return {};
  }

  Status close(Context& ctx) override {
    GROUNDED_RETURN_IF_ERROR(writer_->close());
    ctx.result() = {{"file", file_}, {"records", writer_->records_written()}, {"bytes", writer_->bytes_written()}};
    return {};
  }

 private:
  std::optional<LogWriter> writer_;
  std::string file_;
};
GROUNDED_REGISTER_NODE(WriteDataNode);

}  // namespace grounded::io

// io.ReadSimilarity: the SimilarityMatrix packets of one stream of a data file
// (io.WriteData) or record log (`grounded run --record`), played back with
// their recorded timestamps and metadata. How chapter 5's follow-up graphs
// reuse the all-pairs alignments of a ch5_multimodal run instead of aligning
// again (thesis §5.6: "the trained SOM was reused").
#include <filesystem>
#include <map>

#include "engine/record_log.h"
#include "engine/registry.h"
#include "nodes/data/signals.h"
#include "nodes/io/input_path_param.h"

namespace grounded::io {

class ReadSimilarityNode : public Node {
 public:
  static Contract contract() {
    Contract c("io.ReadSimilarity",
               "Reads the SimilarityMatrix packets of a data file written by io.WriteData (or a record log)");
    c.output("similarity", "SimilarityMatrix", "each recorded matrix, with its item names and metadata")
        .param_string("path", std::nullopt, "the data file")
        .param_string("stream", "", "the stream to read; empty: the file's only stream of SimilarityMatrix");
    add_relative_to_param(c);
    return c;
  }

  Status process(Context& ctx) override {
    ctx.stop();
    const std::string given = ctx.param<std::string>("path");
    const std::filesystem::path path = resolve_input_path(ctx);
    if (!std::filesystem::exists(path)) return node_error(ctx, "no data file " + path.string());
    auto reader = LogReader::open(path.string());
    if (!reader) return node_error(ctx, reader.error().message());
    const nlohmann::json streams = reader->header().value("streams", nlohmann::json::array());
    const auto name_of = [&](uint32_t s) {
      return s < streams.size() && streams[s].is_object() ? streams[s].value("name", "") : std::string();
    };
    const std::string wanted = ctx.param<std::string>("stream");
    const PayloadType& type = payload_type<data::SimilarityMatrix>();
    std::map<uint32_t, std::vector<Packet>> found;  // stream index -> its matrices
    while (true) {
      auto rec = reader->next();
      if (!rec) return node_error(ctx, rec.error().message());
      if (!rec->has_value()) break;
      const LogRecord& r = **rec;
      if (r.type != type.name || (!wanted.empty() && name_of(r.stream) != wanted)) continue;
      auto payload = type.deserialize(r.payload);
      if (!payload) return node_error(ctx, path.string() + ": stream '" + name_of(r.stream) + "': " + payload.error().message());
      found[r.stream].push_back(
          Packet(*payload, &type, r.timestamp_ns, r.meta.empty() ? nullptr : std::make_shared<const Metadata>(r.meta)));
    }
    if (reader->truncated()) return node_error(ctx, path.string() + " is cut short (its writer did not finish)");
    if (found.empty())
      return node_error(ctx, path.string() + " holds no SimilarityMatrix" +
                                 (wanted.empty() ? std::string() : " on stream '" + wanted + "'"));
    if (found.size() > 1) {
      std::string names;
      for (const auto& [s, _] : found) names += (names.empty() ? "'" : ", '") + name_of(s) + "'";
      return node_error(ctx, path.string() + " holds matrices on streams " + names + ": set 'stream' to one of them");
    }
    const auto& [stream, packets] = *found.begin();
    ctx.result() = {{"file", given}, {"stream", name_of(stream)}, {"matrices", packets.size()},
                    {"items", packets.back().get<data::SimilarityMatrix>().items.size()}};
    for (const auto& p : packets) ctx.emit_packet("similarity", p);
    return {};
  }
};
GROUNDED_REGISTER_NODE(ReadSimilarityNode);

}  // namespace grounded::io

// io.WriteImage: colour frames as PNG files named from the packet's
// interaction (e.g. one thumbnail per object for the figures: wire it to
// vision.ObjectCrop's colour_crop with once_per: object).
#include <map>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "engine/registry.h"
#include "nodes/data/image.h"

namespace grounded::io {

class WriteImageNode : public Node {
 public:
  static Contract contract() {
    return Contract("io.WriteImage", "Writes colour frames as PNG files under the run's output folder")
        .input("in", "Image", "colour frames; their metadata names the files")
        .param_string("path", std::nullopt,
                      "file name pattern, relative to the run's output folder; {object}, {trial}, {behaviour}, "
                      "{block} and {n} (packet count, from 0) are replaced. An object name with '/' (e.g. "
                      "red_bucket/flipped) makes a folder")
        .param_enum("once_per", {"packet", "object", "interaction"}, "packet",
                    "packet: every frame; object: only the first frame of each object; interaction: the first "
                    "of each (object, trial, behaviour)")
        .check_params([](const nlohmann::json& params, const ParamCheckEnv&) {
          std::vector<ParamProblem> out;
          const auto path = params.at("path").get<std::string>();
          if (path.empty()) out.push_back({"path", "is empty"});
          else if (!path.ends_with(".png")) out.push_back({"path", "must end in .png, got '" + path + "'"});
          return out;
        });
  }

  Status open(Context& ctx) override {
    pattern_ = ctx.param<std::string>("path");
    once_per_ = ctx.param<std::string>("once_per");
    return {};
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("in");
    const Metadata& m = p.meta();
    const size_t n = count_++;
    if (once_per_ != "packet") {
      const std::string key =
          once_per_ == "object" ? m.object : m.object + "\n" + std::to_string(m.trial) + "\n" + m.behaviour;
      if (!seen_.insert(key).second) return {};
    }
    const cv::Mat& bgr = p.get<data::Image>().bgr;
    if (bgr.empty()) return node_error(ctx, "packet " + std::to_string(n) + " holds an empty image");
    const std::string name = expand(m, n);
    if (auto [it, fresh] = written_.emplace(name, n); !fresh)
      return node_error(ctx, "packets " + std::to_string(it->second) + " and " + std::to_string(n) +
                                 " both map to '" + name +
                                 "'; add {trial}, {behaviour} or {n} to 'path' or set once_per");
    const auto full = ctx.output_path(name);
    if (full.has_parent_path()) std::filesystem::create_directories(full.parent_path());
    bool ok = false;
    try {
      ok = cv::imwrite(full.string(), bgr);
    } catch (const cv::Exception& e) {
      return node_error(ctx, full.string() + ": " + e.what());
    }
    if (!ok) return node_error(ctx, full.string() + ": cannot write PNG");
    files_.push_back(name);
    return {};
  }

  Status close(Context& ctx) override {
    ctx.result() = {{"files", files_}};
    return {};
  }

 private:
  std::string expand(const Metadata& m, size_t n) const {
    const std::map<std::string, std::string> fields = {
        {"{object}", m.object.empty() ? "item" + std::to_string(n) : m.object},
        {"{trial}", m.trial >= 0 ? std::to_string(m.trial) : std::string()},
        {"{behaviour}", m.behaviour},
        {"{block}", m.block},
        {"{n}", std::to_string(n)}};
    std::string out;
    for (size_t i = 0; i < pattern_.size();) {
      bool replaced = false;
      for (const auto& [key, value] : fields)
        if (pattern_.compare(i, key.size(), key) == 0) {
          out += value;
          i += key.size();
          replaced = true;
          break;
        }
      if (!replaced) out += pattern_[i++];
    }
    return out;
  }

  std::string pattern_, once_per_;
  size_t count_ = 0;
  std::set<std::string> seen_;
  std::map<std::string, size_t> written_;
  std::vector<std::string> files_;
};
GROUNDED_REGISTER_NODE(WriteImageNode);

}  // namespace grounded::io

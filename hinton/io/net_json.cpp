#include "hinton/io/net_json.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/type_resolver_util.h>

#include <cctype>
#include <fstream>
#include <memory>
#include <sstream>

#include "hinton/io/json_keys.hpp"
#include "hinton/io/net_proto.hpp"
#include "hinton/io/network_error.hpp"

namespace hinton {
namespace {

bool ends_number(char c) {
  return !(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-');
}

// protobuf 3.21 prints -0.0 as the JSON number -0, which its parser reads back as +0.0 (it takes
// the integer path). Rewriting every bare -0 token outside strings as -0.0 keeps the sign.
std::string keep_negative_zero(const std::string& json) {
  std::string out;
  out.reserve(json.size() + 8);
  bool in_string = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    out.push_back(c);
    if (in_string) {
      if (c == '\\' && i + 1 < json.size())
        out.push_back(json[++i]);
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '-' && i + 1 < json.size() && json[i + 1] == '0' &&
               (i + 2 == json.size() || ends_number(json[i + 2])) && (i == 0 || ends_number(json[i - 1]))) {
      out += "0.0";
      ++i;
    }
  }
  return out;
}

// Binary serialisation with sorted map keys: protobuf's Map iterates in an unspecified order, so
// MessageToJsonString could print `metadata` differently for equal networks.
std::string deterministic_binary(const pb::Network& message) {
  std::string binary;
  {
    google::protobuf::io::StringOutputStream stream(&binary);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    message.SerializeToCodedStream(&coded);
  }
  return binary;
}

}  // namespace

std::string net_to_json(const NetSpec& spec) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;  // explicit files: ids 0, biases 0, empty names
  static const std::unique_ptr<google::protobuf::util::TypeResolver> resolver(
      google::protobuf::util::NewTypeResolverForDescriptorPool("type.googleapis.com",
                                                               google::protobuf::DescriptorPool::generated_pool()));
  const pb::Network message = to_proto(spec);
  std::string json;
  const auto status = google::protobuf::util::BinaryToJsonString(
      resolver.get(), "type.googleapis.com/" + message.GetDescriptor()->full_name(), deterministic_binary(message),
      &json, options);
  if (!status.ok()) throw std::runtime_error("cannot print network as JSON: " + status.ToString());
  return keep_negative_zero(json);
}

NetSpec net_from_json(std::string_view json, const std::string& source) {
  pb::Network message;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;  // a misspelt key must not silently become a default
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), &message, options);
  if (!status.ok()) {
    throw NetworkError(source, {"not a valid network JSON file: " + std::string(status.message())});
  }
  if (auto duplicates = duplicate_key_errors(json); !duplicates.empty()) {
    throw NetworkError(source, std::move(duplicates));
  }
  return to_spec(message, source);
}

NetSpec load_net_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw isee::InputError(path.string() + ": network file not found (or not a regular file)");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw isee::InputError(path.string() + ": cannot read network file");
  return net_from_json(text.str(), path.string());
}

void save_net_file(const NetSpec& spec, const std::filesystem::path& path) {
  const std::string json = net_to_json(spec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << json;
  out.flush();
  if (!out) throw isee::InputError(path.string() + ": cannot write network file");
}

}  // namespace hinton

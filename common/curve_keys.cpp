#include "common/curve_keys.hpp"

#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <zmq.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/app.hpp"

namespace isee::curve {
namespace fs = std::filesystem;
namespace {

struct Line {
  int number;
  std::string text;  // comment stripped, trimmed
};

std::vector<Line> meaningful_lines(const fs::path& file, const std::string& role) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError(role + " '" + file.string() + "' is a directory, not a key file");
  std::ifstream in(file);
  if (!in) throw InputError("cannot read " + role + " '" + file.string() + "': " + std::strerror(errno));
  std::vector<Line> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    // '#' is a Z85 digit too, but never the first of a key (it would overflow 32 bits): a comment
    // is a '#' that starts the line or follows a blank.
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    for (std::size_t i = b + 1; i < line.size(); ++i)
      if (line[i] == '#' && (line[i - 1] == ' ' || line[i - 1] == '\t')) {
        line.resize(i);
        break;
      }
    const auto e = line.find_last_not_of(" \t\r");
    out.push_back({n, line.substr(b, e - b + 1)});
  }
  return out;
}

// The key itself if `text` is a valid Z85 CURVE key, else an InputError naming file and line.
std::string checked_key(const std::string& text, const fs::path& file, int line) {
  const std::string where = "'" + file.string() + "' line " + std::to_string(line);
  if (text.size() != kKeyChars)
    throw InputError(where + ": a CURVE key is " + std::to_string(kKeyChars) + " Z85 characters (32 bytes), found " +
                     std::to_string(text.size()) + " characters");
  std::array<std::uint8_t, 32> raw{};
  if (zmq_z85_decode(raw.data(), text.c_str()) == nullptr)
    throw InputError(where + ": '" + text + "' is not Z85 text (isee keygen writes valid keys)");
  return text;
}

std::string only_key(const fs::path& file, const std::string& role) {
  const auto lines = meaningful_lines(file, role);
  if (lines.empty()) throw InputError(role + " '" + file.string() + "' holds no key");
  if (lines.size() > 1)
    throw InputError(role + " '" + file.string() + "' holds more than one line (line " +
                     std::to_string(lines[1].number) + "); a key file holds exactly one key");
  return checked_key(lines[0].text, file, lines[0].number);
}

void write_file(const fs::path& path, const std::string& text, fs::perms mode) {
  {
    std::ofstream out(path, std::ios::trunc);
    if (!out) throw InputError("cannot write '" + path.string() + "': " + std::strerror(errno));
    // Restrict before the secret is written, so it is never readable by others.
    fs::permissions(path, mode, fs::perm_options::replace);
    out << text;
    if (!out.flush()) throw InputError("cannot write '" + path.string() + "'");
  }
  fs::permissions(path, mode, fs::perm_options::replace);
}

}  // namespace

KeyPair generate_key_pair() {
  std::array<char, 41> pub{}, sec{};
  if (zmq_curve_keypair(pub.data(), sec.data()) != 0)
    throw std::runtime_error(std::string("libzmq cannot make CURVE keys: ") + zmq_strerror(zmq_errno()));
  return {pub.data(), sec.data()};
}

void write_key_pair(const fs::path& dir, const std::string& name, const KeyPair& keys, bool force) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw InputError("key name '" + name + "' must be a plain file name (e.g. evosun)");
  fs::create_directories(dir);
  const auto key = dir / (name + ".key");
  const auto pub = dir / (name + ".pub");
  if (!force)
    for (const auto& p : {key, pub})
      if (fs::exists(p)) throw InputError("'" + p.string() + "' exists; give --force to replace it");
  write_file(key, "# CURVE secret key '" + name + "' (isee keygen). Keep it private.\n" + keys.secret_key + "\n",
             fs::perms::owner_read | fs::perms::owner_write);
  write_file(
      pub,
      "# CURVE public key '" + name + "' (isee keygen): give it to peers and allowlists.\n" + keys.public_key + "\n",
      fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
}

KeyPair load_secret_key(const fs::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0)
    throw InputError("cannot read secret key file '" + file.string() + "': " + std::strerror(errno));
  if (st.st_mode & (S_IROTH | S_IWOTH))
    throw InputError("secret key file '" + file.string() + "' is accessible by other users (mode " + [&] {
      std::ostringstream o;
      o << std::oct << (st.st_mode & 0777);
      return o.str();
    }() + "); chmod 600 it");
  if (st.st_mode & S_IRGRP) spdlog::warn("secret key file '{}' is readable by its group", file.string());
  KeyPair k;
  k.secret_key = only_key(file, "secret key file");
  std::array<char, 41> pub{};
  if (zmq_curve_public(pub.data(), k.secret_key.c_str()) != 0)
    throw InputError("secret key file '" + file.string() + "': libzmq cannot derive its public key");
  k.public_key = pub.data();
  return k;
}

std::string load_public_key(const fs::path& file) { return only_key(file, "public key file"); }

std::map<std::string, std::string> load_allowlist(const fs::path& file_or_dir) {
  std::map<std::string, std::string> allowed;
  std::error_code ec;
  if (fs::is_directory(file_or_dir, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(file_or_dir))
      if (e.path().extension() == ".pub") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) allowed.emplace(load_public_key(f), f.stem().string());
  } else {
    if (file_or_dir.extension() == ".key")
      throw InputError("allowlist '" + file_or_dir.string() +
                       "' is a secret key file; an allowlist holds public keys (.pub)");
    for (const auto& l : meaningful_lines(file_or_dir, "allowlist")) {
      const auto space = l.text.find_first_of(" \t");
      const std::string key = checked_key(l.text.substr(0, space), file_or_dir, l.number);
      std::string name = space == std::string::npos ? "" : l.text.substr(l.text.find_first_not_of(" \t", space));
      if (name.empty()) name = file_or_dir.stem().string() + ":" + std::to_string(l.number);
      allowed.emplace(key, name);
    }
  }
  if (allowed.empty())
    throw InputError("allowlist '" + file_or_dir.string() + "' holds no public keys" +
                     (fs::is_directory(file_or_dir, ec) ? " (no *.pub files)" : "") +
                     ": every client would be refused");
  return allowed;
}

ServerSecurity load_server_security(const std::string& secret_file, const std::string& allowlist,
                                    const std::string& secret_flag, const std::string& allow_flag) {
  if (secret_file.empty() && allowlist.empty()) return {};
  if (allowlist.empty()) throw InputError(secret_flag + " needs " + allow_flag + " (the client keys to admit)");
  if (secret_file.empty()) throw InputError(allow_flag + " needs " + secret_flag + " (this server's key pair)");
  return {load_secret_key(secret_file), load_allowlist(allowlist)};
}

ClientSecurity load_client_security(const std::string& server_key_file, const std::string& secret_file,
                                    const std::string& server_key_flag, const std::string& secret_flag) {
  if (server_key_file.empty()) return {};
  if (secret_file.empty())
    throw InputError(server_key_flag + " needs " + secret_flag +
                     " (this client's key pair, in the server's allowlist)");
  return {load_public_key(server_key_file), load_secret_key(secret_file)};
}

void check_message_limit(std::int64_t max_message_bytes, bool curve, const std::string& what) {
  if (max_message_bytes <= 0) throw InputError(what + " must be positive, got " + std::to_string(max_message_bytes));
  if (curve && max_message_bytes < kMinMessageBytes)
    throw InputError(what + " of " + std::to_string(max_message_bytes) + " bytes is below " +
                     std::to_string(kMinMessageBytes) +
                     ": with CURVE, libzmq applies it to the handshake too (INITIATE is 257 bytes and more)");
}

}  // namespace isee::curve

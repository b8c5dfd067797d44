#pragma once
// CURVE key files and allowlists (docs/protocols/farm.md, "Security"). Every file is text, keys
// are 40-character Z85 (32 bytes), blank lines are ignored, and '#' starts a comment at the start
// of a line or after a blank (inside a key it is a Z85 digit).
//   NAME.key  the secret key of a daemon or client, one line; must not be readable by others
//   NAME.pub  its public key, one line
//   allowlist a file of public keys, one per line, each optionally followed by a name that the
//             logs show (a NAME.pub is an allowlist of one), or a directory: every *.pub in it,
//             named after the file
// Errors are isee::InputError naming the file (and line).
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace isee::curve {

inline constexpr std::size_t kKeyChars = 40;  // Z85 of 32 bytes

// The smallest ZMQ_MAXMSGSIZE that CURVE survives: libzmq applies the limit to handshake commands
// too, and INITIATE is 257 bytes plus metadata (socket type, a routing id of up to 255 bytes).
inline constexpr std::int64_t kMinMessageBytes = 1024;

struct KeyPair {
  std::string public_key;  // Z85
  std::string secret_key;  // Z85
};

// A fresh pair from libzmq (libsodium). Throws std::runtime_error if libzmq lacks CURVE.
KeyPair generate_key_pair();

// Writes DIR/NAME.key (mode 0600) and DIR/NAME.pub; DIR is created. Refuses (InputError) to
// replace either file unless `force`; NAME must be a plain file name.
void write_key_pair(const std::filesystem::path& dir, const std::string& name, const KeyPair& keys, bool force);

// Reads a NAME.key; the public half is derived from the secret one. Refuses a file that others
// (not owner or group) may read; warns when its group may (Kubernetes mounts Secrets 0440 for a
// pod's fsGroup).
KeyPair load_secret_key(const std::filesystem::path& file);

// Reads a NAME.pub (or any file holding exactly one key).
std::string load_public_key(const std::filesystem::path& file);

// Public key -> name. Refuses an allowlist without keys (it would shut every client out).
std::map<std::string, std::string> load_allowlist(const std::filesystem::path& file_or_dir);

// The socket side of a server: its key pair and who may connect. Disabled when empty.
struct ServerSecurity {
  KeyPair keys;
  std::map<std::string, std::string> allowed;
  // Refusals of one peer host for one reason are warned about once per this interval, the rest
  // logged at debug level and counted in the next warning (refused clients retry every ~100 ms).
  std::chrono::seconds refusal_warning_interval{10};
  bool enabled() const { return !keys.secret_key.empty(); }
};

// The socket side of a client: the server's public key and the client's own pair.
struct ClientSecurity {
  std::string server_key;
  KeyPair keys;
  bool enabled() const { return !server_key.empty(); }
};

// From command-line flags: both empty = plaintext; one without the other is an InputError (a
// CURVE server without an allowlist would admit anyone: libzmq 4.3 needs a ZAP handler for that).
ServerSecurity load_server_security(const std::string& secret_file, const std::string& allowlist,
                                    const std::string& secret_flag = "--curve-secret",
                                    const std::string& allow_flag = "--curve-allow");
ClientSecurity load_client_security(const std::string& server_key_file, const std::string& secret_file,
                                    const std::string& server_key_flag = "--server-key",
                                    const std::string& secret_flag = "--curve-secret");

// Refuses (InputError naming `what`) a message limit that CURVE handshakes would not survive.
void check_message_limit(std::int64_t max_message_bytes, bool curve, const std::string& what);

}  // namespace isee::curve

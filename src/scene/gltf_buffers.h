// Buffers stored in files of their own (a `uri` that is not a data URI,
// glTF 2.0 section 3.6.1.1). tinygltf reads every such file whole, used or
// not, and compares its size with byteLength only afterwards: a buffer
// naming a 2 GB file was read whole, 200 unused buffers naming one 20 MB
// file were read 200 times. So the loader (scene/gltf_load.h) hands
// tinygltf a text in which each one is a one-byte data URI, and reads
// itself, after the size check, only the files some accessor uses (through
// a buffer view: its own or its sparse indices' or values'). The others
// stay empty: nothing reads them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "util/json_reader.h"

namespace ps {

struct ExternalBuffer {
  size_t index = 0;          // in the file's buffers
  std::string uri;           // as written (percent-encoded)
  uint64_t byte_length = 0;  // the buffer's byteLength
  bool used = false;         // some accessor reads it
  // Where its uri and byteLength values lie in the JSON text.
  size_t uri_begin = 0, uri_end = 0, length_begin = 0, length_end = 0;
};

// The buffers of `root` (as check_gltf_json accepted it) with a file uri
// and a byteLength; a buffer without byteLength is left to tinygltf, which
// refuses it before reading anything.
std::vector<ExternalBuffer> external_buffers(const JsonValue& root);

// `json` (the text `root` was parsed from) with every external buffer's
// uri a one-byte data URI and its byteLength 1.
std::string without_buffer_files(const std::string& json, const std::vector<ExternalBuffer>& buffers);

// The file a `uri` (not a data URI) of the glTF file `gltf_path` names:
// the uri percent-decoded as tinygltf decodes it (its dlib::urldecode: %XX
// a byte, '+' a space), beside the glTF file.
std::string file_beside(const std::string& gltf_path, const std::string& uri);

// Puts back each buffer's uri and reads the used ones' files into
// model.buffers, each after checking that it is a regular file of
// byteLength bytes; the unused ones' data stay empty. Files are found
// beside the glTF file `gltf_path` (the uri percent-decoded as tinygltf
// decodes it). Throws InputError("<gltf_path>: buffer i's file ...") or,
// out of memory, RunError naming the file.
void read_buffer_files(const std::vector<ExternalBuffer>& buffers, const std::string& gltf_path,
                       tinygltf::Model& model);

}  // namespace ps

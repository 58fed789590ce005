// tinygltf compiled from its header with the fuzzer's instrumentation, in
// place of the Debian shared library, so coverage reaches the JSON parser.
// The target defines TINYGLTF_NO_STB_IMAGE(_WRITE) for every file: the loader
// installs its own image callback and never decodes or writes images.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>

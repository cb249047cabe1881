// A structural check of FBX bytes before Assimp reads them. Assimp 5.2's FBX reader trusts
// the file's lengths and counts: a damaged file can make it abort on an assertion, read past
// its buffer, allocate gigabytes for an array the bytes cannot hold, or recurse without end.
// The check walks the file as the format defines it (the binary record tree, as
// src/fbx/fbx-tree.ts's BinaryReader does; or the ASCII tokens, as Assimp's tokenizer takes
// them) in one pass, without copies, bounds the model hierarchy Assimp will recurse through,
// and refuses what does not add up with a typed ValoError naming the byte or the line.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace valo {

enum class FbxKind { Binary, Ascii, Other };

/**
 * How Assimp's FBX importer will take these bytes: Binary when they start with "Kaydara FBX
 * Binary" (Assimp's own test; the rest of the 21-byte magic is not read), Ascii when they
 * carry an ASCII FBX header or `named_fbx` (the file's extension is .fbx: Assimp then reads
 * them as ASCII FBX), Other when they are not FBX at all.
 */
FbxKind sniffFbx(const std::uint8_t* data, std::size_t size, bool named_fbx);

/**
 * Walks a binary FBX file's record tree and inflates every compressed array (into a small
 * scratch buffer; nothing is kept). Throws ValoError FBX_DAMAGED (what is wrong, at which
 * byte), FBX_TEXT_MANGLED (a damaged file that is all UTF-8: a binary file saved as text, as
 * the TS preflight says) or FBX_BIG_ENDIAN (Assimp reads only little-endian files); `file`
 * starts messages.
 */
void checkBinaryFbx(const std::uint8_t* data, std::size_t size, const std::string& file);

/**
 * Checks an ASCII FBX file's structure as Assimp's tokenizer and parser will see it (up to
 * its first NUL byte, where Assimp stops reading): balanced braces nesting at most
 * kMaxFbxDepth deep, closed strings, values separated as Assimp requires, words that start
 * like numbers parsing as numbers, `*N` arrays holding exactly N values. Throws ValoError
 * FBX_DAMAGED.
 */
void checkAsciiFbx(const std::uint8_t* data, std::size_t size, const std::string& file);

/**
 * sniffFbx, then the check for the kind found; Other passes unchecked. Both checks also
 * refuse models whose parent links form a cycle, nest deeper than kMaxFbxHierarchyDepth or
 * make more than kMaxFbxHierarchyNodes nodes, and a file whose first bytes are a damaged
 * binary magic (Assimp would read it as ASCII) is FBX_DAMAGED as a binary file.
 */
FbxKind checkFbx(const std::uint8_t* data, std::size_t size, const std::string& file, bool named_fbx);

/** Records (or braces) nest at most this deep, as in the TS reader. */
constexpr int kMaxFbxDepth = 64;

/** Models (Objects' Model nodes, parented by Connections' "OO" links) nest at most this deep. */
constexpr std::uint32_t kMaxFbxHierarchyDepth = 1000;

/** At most this many nodes once every model is counted under each of its parents. */
constexpr std::uint64_t kMaxFbxHierarchyNodes = 1000000;

/** A decompressed array may not exceed this many bytes, as in the TS reader. */
constexpr std::uint64_t kMaxFbxArrayBytes = std::uint64_t{1} << 30;

}  // namespace valo

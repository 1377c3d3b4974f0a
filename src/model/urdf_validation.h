#pragma once
// URDF text is untrusted input (a file from a colleague, a download): checks that run before
// and after urdfdom, so that no URDF crashes, hangs or is silently read as another robot
// (docs/reliability.md, "URDF files").
//
//  - check_urdf_text, before any XML parser sees the text: a scan (no recursion) that bounds
//    the element nesting and the element count (TinyXML parses nesting recursively: 100,000
//    nested elements overflowed the stack), and refuses a document type declaration and any
//    entity reference other than XML's five and character references (TinyXML expands none
//    and reads no external file; refusing them says so instead of keeping "&x;" as text), and
//    refuses text that is not UTF-8 (TinyXML reads past the end of a truncated sequence).
//  - check_urdf_values, on the raw XML: every number of the elements the chain uses, as
//    written (urdfdom logs "Could not parse inertial element" and drops the inertia, keeping
//    the link): <origin xyz rpy>, <mass value>, the six <inertia> moments (finite, and the
//    tensor positive semidefinite), <axis xyz> (finite, not zero), <limit>, <dynamics>.
//    Refused with the element.
//  - check_urdf_tree, on urdfdom's model: a kinematic loop (a link its own parent, two links
//    each other's) would make the walk from tip to base endless.
#include <cstddef>
#include <string>

namespace urdf {
class ModelInterface;
}

namespace hic::model {

inline constexpr std::size_t kMaxUrdfNesting = 64;          // the PUMA's URDF nests 5 deep
inline constexpr std::size_t kMaxUrdfElements = 1'000'000;  // the PUMA's has about 150

// Each throws hic::InputError at `source` (the file) naming the element or position.
void check_urdf_text(const std::string& text, const std::string& source);
void check_urdf_values(const std::string& text, const std::string& source);
// Non-const: on a loop it cuts urdfdom's shared_ptr cycle (which would leak the model).
void check_urdf_tree(urdf::ModelInterface& robot, const std::string& source);

}  // namespace hic::model

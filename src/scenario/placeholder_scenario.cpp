// Removed once this layer has a source file of its own.
namespace hic { [[maybe_unused]] static int placeholder_scenario = 0; }

// The built-in node library. The adapters register themselves from static
// initialisers; this file exists so that the library is never empty and gives
// the CLI one symbol to reference, which keeps the linker from dropping it.
namespace grounded {
extern "C" const char* grounded_builtin_nodes_anchor() { return "grounded built-in nodes"; }
}  // namespace grounded

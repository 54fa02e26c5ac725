// The call graph of an AVR image, read from what avr-objdump prints of it:
// which function calls or tail-jumps to which, what each pushes on the
// stack, and the cycles in the graph (recursion).
//
// Indirect calls (icall, ijmp) are taken to reach every function whose
// address the image takes, so recursion through a function pointer is found
// too. Which functions those are comes from the relocations the link kept
// (--emit-relocs): a program-memory address stored in data or flash, or
// loaded by an ldi pair, pointing at a function's first instruction. Bytes
// that merely equal a function's word address (a table of numbers) are not
// pointers, and do not count. The ijmp of libgcc's switch helper lands in its caller's table
// of jumps, which are read as the caller's own jumps.
#ifndef RONNY_TEST_FIRMWARE_AVR_CALL_GRAPH_HPP
#define RONNY_TEST_FIRMWARE_AVR_CALL_GRAPH_HPP

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ronny::firmware::test {

struct AvrFunction {
    std::string name;
    uint32_t start = 0; // byte address
    uint32_t size = 0;  // bytes
    // Pushed by the function itself: push, rcall .+0, the frame it
    // allocates below the stack pointer.
    uint32_t frameBytes = 0;
    std::set<size_t> calls; // call, rcall, icall: a return address on the stack
    std::set<size_t> jumps; // jmp, rjmp, ijmp into another function: a tail call
    bool indirect = false;  // holds an icall or ijmp of its own
};

class CallGraph {
public:
    // From `avr-objdump -t` (symbols), `-d` (disassembly) and `-r`
    // (relocations). An image linked without its relocations is refused:
    // its function pointers could not be found.
    static CallGraph parse(const std::string &symbols, const std::string &disassembly,
                           const std::string &relocations);

    const std::vector<AvrFunction> &functions() const { return functions_; }
    std::optional<size_t> find(const std::string &name) const;
    // Names of the functions whose address the image holds.
    std::vector<std::string> addressTaken() const;
    // Each cycle once, as the names (with addresses) of its functions.
    std::vector<std::vector<std::string>> cycles() const;
    bool reaches(size_t from, size_t to) const;
    // Most bytes of stack a call of `root` can take: its frame plus the
    // deepest callee's (and two bytes per return address). Only for a graph
    // without cycles.
    uint32_t worstStack(size_t root) const;
    // The functions on that deepest path.
    std::vector<std::string> deepestPath(size_t root) const;

private:
    std::optional<size_t> containing(uint32_t address) const;
    std::string label(size_t index) const;
    std::vector<AvrFunction> functions_; // by start address
    std::set<size_t> addressTaken_;
};

} // namespace ronny::firmware::test

#endif

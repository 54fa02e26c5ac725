#include "tests/firmware/avr/call_graph.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace ronny::firmware::test {
namespace {

uint32_t hex(const std::string &text) { return static_cast<uint32_t>(std::stoul(text, nullptr, 16)); }

std::vector<std::string> lines(const std::string &text)
{
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        result.push_back(line);
    return result;
}

struct Symbol {
    uint32_t address;
    uint32_t size;
    bool function; // code (F, or libgcc's sized untyped symbols), not an object
    std::string name;
};

// `avr-objdump -t`: "0000019e g     F .text	000000f4 main".
std::vector<Symbol> textSymbols(const std::string &table)
{
    static const std::regex row(R"(^([0-9a-f]+) (.{7}) \.text\t([0-9a-f]+) (?:\.hidden )?(\S+)$)");
    std::vector<Symbol> symbols;
    for (const std::string &line : lines(table)) {
        std::smatch m;
        if (!std::regex_match(line, m, row))
            continue;
        const std::string flags = m[2];
        const uint32_t size = hex(m[3]);
        if (size == 0 || flags.find('d') != std::string::npos)
            continue;
        symbols.push_back({hex(m[1]), size, flags.find('O') == std::string::npos, m[4]});
    }
    return symbols;
}

struct Relocation {
    std::string type;
    std::string symbol; // a symbol's name, or a section's (".text")
    uint32_t addend;
};

// `avr-objdump -r`: "000001cc R_AVR_LO8_LDI_GS  twi_send" or
// "0000008c R_AVR_16_PM       .text+0x00001138", under a heading per section.
std::vector<Relocation> relocations(const std::string &records)
{
    static const std::regex row(R"(^[0-9a-f]+ (R_AVR_\S+)\s+([^+\s]+)(?:\+0x([0-9a-f]+))?\s*$)");
    std::vector<Relocation> result;
    for (const std::string &line : lines(records)) {
        std::smatch m;
        if (std::regex_match(line, m, row))
            result.push_back({m[1], m[2], m[3].matched ? hex(m[3]) : 0});
    }
    return result;
}

// The kinds that hold a program-memory (word) address: a pointer stored in
// data or flash, and the low half of an ldi pair loading one. The _NEG kinds
// are the switch helper's table base, not a function.
bool takesCodeAddress(const std::string &type)
{
    return type == "R_AVR_16_PM" || type == "R_AVR_LO8_LDI_PM" || type == "R_AVR_LO8_LDI_GS";
}

struct Instruction {
    uint32_t address;
    std::string mnemonic;
    std::string operands;
    std::optional<uint32_t> target; // of a call, jump or branch
};

// `avr-objdump -d`: "    22f8:	0c 94 fc 23 	jmp	0x47f8	; 0x47f8 <__tablejump2__>".
std::vector<Instruction> instructions(const std::string &disassembly)
{
    static const std::regex row(R"(^\s*([0-9a-f]+):\t[0-9a-f ]+\t(\S+)(?:\t(.*))?$)");
    static const std::regex commentTarget(R"(; 0x([0-9a-f]+))");
    static const std::regex operandTarget(R"(^0x([0-9a-f]+))");
    std::vector<Instruction> result;
    for (const std::string &line : lines(disassembly)) {
        std::smatch m;
        if (!std::regex_match(line, m, row))
            continue;
        Instruction instruction{hex(m[1]), m[2], m[3], std::nullopt};
        const std::string &name = instruction.mnemonic;
        const bool transfer = name == "call" || name == "rcall" || name == "jmp" || name == "rjmp" ||
                              name.rfind("br", 0) == 0;
        std::smatch t;
        if (transfer && std::regex_search(instruction.operands, t, commentTarget))
            instruction.target = hex(t[1]);
        else if (transfer && std::regex_search(instruction.operands, t, operandTarget))
            instruction.target = hex(t[1]);
        result.push_back(instruction);
    }
    return result;
}

bool isTableJumpHelper(const std::string &name) { return name.rfind("__tablejump", 0) == 0; }

} // namespace

std::optional<size_t> CallGraph::containing(uint32_t address) const
{
    auto after = std::upper_bound(functions_.begin(), functions_.end(), address,
                                  [](uint32_t a, const AvrFunction &f) { return a < f.start; });
    if (after == functions_.begin())
        return std::nullopt;
    const size_t index = static_cast<size_t>(after - functions_.begin()) - 1;
    const AvrFunction &f = functions_[index];
    if (address >= f.start + f.size)
        return std::nullopt;
    return index;
}

std::optional<size_t> CallGraph::find(const std::string &name) const
{
    for (size_t i = 0; i < functions_.size(); ++i)
        if (functions_[i].name == name)
            return i;
    return std::nullopt;
}

std::string CallGraph::label(size_t index) const
{
    std::ostringstream text;
    text << functions_[index].name << "@0x" << std::hex << functions_[index].start;
    return text.str();
}

std::vector<std::string> CallGraph::addressTaken() const
{
    std::vector<std::string> names;
    for (size_t index : addressTaken_)
        names.push_back(functions_[index].name);
    return names;
}

CallGraph CallGraph::parse(const std::string &symbols, const std::string &disassembly,
                           const std::string &relocationRecords)
{
    CallGraph graph;
    for (const Symbol &symbol : textSymbols(symbols)) {
        if (!symbol.function)
            continue;
        AvrFunction function;
        function.name = symbol.name;
        function.start = symbol.address;
        function.size = symbol.size;
        graph.functions_.push_back(function);
    }
    std::sort(graph.functions_.begin(), graph.functions_.end(),
              [](const AvrFunction &a, const AvrFunction &b) { return a.start < b.start; });
    graph.functions_.erase(std::unique(graph.functions_.begin(), graph.functions_.end(),
                                       [](const AvrFunction &a, const AvrFunction &b) { return a.start == b.start; }),
                           graph.functions_.end());
    if (graph.functions_.empty())
        throw std::runtime_error("no functions in the symbol table");

    std::map<std::string, uint32_t> symbolAddress{{".text", 0}};
    for (const Symbol &symbol : textSymbols(symbols))
        symbolAddress.emplace(symbol.name, symbol.address);
    const std::vector<Relocation> records = relocations(relocationRecords);
    if (records.empty())
        throw std::runtime_error("the image has no relocations (link it with --emit-relocs)");
    for (const Relocation &record : records) {
        auto symbol = symbolAddress.find(record.symbol);
        if (!takesCodeAddress(record.type) || symbol == symbolAddress.end())
            continue;
        const uint32_t target = symbol->second + record.addend;
        if (auto taken = graph.containing(target); taken && graph.functions_[*taken].start == target)
            graph.addressTaken_.insert(*taken);
    }

    std::optional<size_t> current;
    int framePointerStep = 0;       // 1 after "in r28, SPL", 2 after "in r29, SPH"
    uint32_t pendingFrameLow = 0;
    for (const Instruction &instruction : instructions(disassembly)) {
        const auto owner = graph.containing(instruction.address);
        if (owner != current) {
            current = owner;
            framePointerStep = 0;
        }
        if (!owner)
            continue;
        AvrFunction &function = graph.functions_[*owner];
        const std::string &op = instruction.mnemonic;
        if (op == "push") {
            function.frameBytes += 1;
        } else if (op == "in" && instruction.operands.rfind("r28, 0x3d", 0) == 0) {
            framePointerStep = 1;
            continue;
        } else if (op == "in" && instruction.operands.rfind("r29, 0x3e", 0) == 0 && framePointerStep == 1) {
            framePointerStep = 2;
            continue;
        } else if (framePointerStep == 2 && op == "sbiw" && instruction.operands.rfind("r28, ", 0) == 0) {
            function.frameBytes += hex(instruction.operands.substr(5));
        } else if (framePointerStep == 2 && op == "subi" && instruction.operands.rfind("r28, ", 0) == 0) {
            pendingFrameLow = hex(instruction.operands.substr(5));
            framePointerStep = 3;
            continue;
        } else if (framePointerStep == 3 && op == "sbci" && instruction.operands.rfind("r29, ", 0) == 0) {
            function.frameBytes += pendingFrameLow + 256u * hex(instruction.operands.substr(5));
        } else if (op == "icall" || op == "eicall" || op == "ijmp" || op == "eijmp") {
            if (!isTableJumpHelper(function.name))
                function.indirect = true;
        } else if (instruction.target) {
            const auto callee = graph.containing(*instruction.target);
            const bool isCall = op == "call" || op == "rcall";
            if (!callee) {
                // Start-up code, the vector table: nothing a cycle could run through.
            } else if (isCall && *callee == *owner && *instruction.target != function.start) {
                function.frameBytes += 2; // "rcall .+0": two bytes of frame, no call
            } else if (isCall) {
                function.calls.insert(*callee);
            } else if (*callee != *owner) {
                function.jumps.insert(*callee);
            }
        }
        framePointerStep = 0;
    }

    for (AvrFunction &function : graph.functions_) {
        if (!function.indirect)
            continue;
        // Which kind the indirect transfer is does not matter for cycles;
        // for the stack, a call is the worse case.
        function.calls.insert(graph.addressTaken_.begin(), graph.addressTaken_.end());
    }
    return graph;
}

std::vector<std::vector<std::string>> CallGraph::cycles() const
{
    // Tarjan's strongly connected components.
    const size_t n = functions_.size();
    std::vector<int> index(n, -1), low(n, 0);
    std::vector<bool> onStack(n, false);
    std::vector<size_t> stack;
    int counter = 0;
    std::vector<std::vector<std::string>> result;
    std::function<void(size_t)> visit = [&](size_t v) {
        index[v] = low[v] = counter++;
        stack.push_back(v);
        onStack[v] = true;
        auto follow = [&](size_t w) {
            if (index[w] < 0) {
                visit(w);
                low[v] = std::min(low[v], low[w]);
            } else if (onStack[w]) {
                low[v] = std::min(low[v], index[w]);
            }
        };
        for (size_t w : functions_[v].calls)
            follow(w);
        for (size_t w : functions_[v].jumps)
            follow(w);
        if (low[v] != index[v])
            return;
        std::vector<size_t> component;
        size_t w;
        do {
            w = stack.back();
            stack.pop_back();
            onStack[w] = false;
            component.push_back(w);
        } while (w != v);
        const bool selfCall = functions_[v].calls.count(v) > 0;
        if (component.size() > 1 || selfCall) {
            std::vector<std::string> names;
            for (size_t member : component)
                names.push_back(label(member));
            std::sort(names.begin(), names.end());
            result.push_back(names);
        }
    };
    for (size_t v = 0; v < n; ++v)
        if (index[v] < 0)
            visit(v);
    return result;
}

bool CallGraph::reaches(size_t from, size_t to) const
{
    std::vector<bool> seen(functions_.size(), false);
    std::vector<size_t> pending{from};
    while (!pending.empty()) {
        const size_t v = pending.back();
        pending.pop_back();
        if (v == to)
            return true;
        if (seen[v])
            continue;
        seen[v] = true;
        for (size_t w : functions_[v].calls)
            pending.push_back(w);
        for (size_t w : functions_[v].jumps)
            pending.push_back(w);
    }
    return false;
}

namespace {

// Worst stack per function and the callee it comes through (acyclic graph).
struct StackBound {
    std::vector<std::optional<uint32_t>> bytes;
    std::vector<std::optional<size_t>> through;
};

uint32_t bound(const std::vector<AvrFunction> &functions, size_t v, StackBound &memo)
{
    if (memo.bytes[v])
        return *memo.bytes[v];
    const AvrFunction &f = functions[v];
    uint32_t worst = f.frameBytes;
    std::optional<size_t> via;
    for (size_t callee : f.calls) {
        const uint32_t viaCall = f.frameBytes + 2 + bound(functions, callee, memo);
        if (viaCall > worst) {
            worst = viaCall;
            via = callee;
        }
    }
    for (size_t callee : f.jumps) {
        // A tail jump leaves after the function's frame is gone.
        const uint32_t viaJump = bound(functions, callee, memo);
        if (viaJump > worst) {
            worst = viaJump;
            via = callee;
        }
    }
    memo.bytes[v] = worst;
    memo.through[v] = via;
    return worst;
}

} // namespace

uint32_t CallGraph::worstStack(size_t root) const
{
    if (!cycles().empty())
        throw std::logic_error("no stack bound for a graph with cycles");
    StackBound memo{std::vector<std::optional<uint32_t>>(functions_.size()),
                    std::vector<std::optional<size_t>>(functions_.size())};
    return bound(functions_, root, memo);
}

std::vector<std::string> CallGraph::deepestPath(size_t root) const
{
    if (!cycles().empty())
        throw std::logic_error("no deepest path in a graph with cycles");
    StackBound memo{std::vector<std::optional<uint32_t>>(functions_.size()),
                    std::vector<std::optional<size_t>>(functions_.size())};
    bound(functions_, root, memo);
    std::vector<std::string> path;
    for (std::optional<size_t> v = root; v; v = memo.through[*v])
        path.push_back(functions_[*v].name);
    return path;
}

} // namespace ronny::firmware::test

// Placeholder translation unit of huygens::solvers: the Ipopt/NLopt adapters are added here by the
// issues that need them (DESIGN.md: solvers knows no robots).
namespace huygens::solvers {}

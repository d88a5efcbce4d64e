#ifndef OMPL_GLIDER_PLANNERS_STOCK_PLANNER_FIXES_
#define OMPL_GLIDER_PLANNERS_STOCK_PLANNER_FIXES_

#include <ompl/control/planners/sst/SST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>

namespace ompl
{
    namespace glider
    {
        /** \brief OMPL 1.5.2's control SST with its witnesses' states and controls freed: SST::freeMemory() deletes
            each witness without freeing them (the ASan+UBSan suite found 1,617 of each leaked in one 0.5 s
            benchmark run). Use it wherever SST would be used; it plans identically. */
        class WitnessFreeingSST : public ompl::control::SST
        {
        public:
            /** \brief Build on a control space information, as SST. */
            using SST::SST;
            /** \brief Free the witnesses' memory, then as SST. */
            ~WitnessFreeingSST() override;
            /** \brief Free the witnesses' memory, then as SST. */
            void clear() override;

        private:
            void freeWitnesses();
        };

        /** \brief BIT* whose progress properties are only its best cost: in OMPL 1.5.2 the others read its implicit
            graph without a lock, and ompl::tools::Benchmark's collector thread then segfaults
            (BITstar::ImplicitGraph::numSamples) while solve() rebuilds the graph. */
        class BenchmarkSafeBITstar : public ompl::geometric::BITstar
        {
        public:
            /** \brief Build on a geometric space information, as BIT*. */
            explicit BenchmarkSafeBITstar(const ompl::base::SpaceInformationPtr &si);
        };
    }  // namespace glider
}  // namespace ompl

#endif

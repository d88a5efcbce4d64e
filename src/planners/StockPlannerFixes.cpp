#include "ompl_glider/planners/StockPlannerFixes.hpp"

#include <vector>

namespace ompl
{
    namespace glider
    {
        WitnessFreeingSST::~WitnessFreeingSST()
        {
            freeWitnesses();
        }

        void WitnessFreeingSST::clear()
        {
            freeWitnesses();
            SST::clear();
        }

        void WitnessFreeingSST::freeWitnesses()
        {
            if (!witnesses_)
                return;
            std::vector<Motion *> witnesses;
            witnesses_->list(witnesses);
            // SST's own freeMemory() deletes the witness objects afterwards; it only forgets their memory.
            for (Motion *witness : witnesses)
            {
                if (witness->state_)
                    si_->freeState(witness->state_);
                if (witness->control_)
                    siC_->freeControl(witness->control_);
                witness->state_ = nullptr;
                witness->control_ = nullptr;
            }
        }

        BenchmarkSafeBITstar::BenchmarkSafeBITstar(const ompl::base::SpaceInformationPtr &si) : BITstar(si)
        {
            for (auto it = plannerProgressProperties_.begin(); it != plannerProgressProperties_.end();)
                it = it->first.rfind("best cost ", 0) == 0 ? std::next(it) : plannerProgressProperties_.erase(it);
        }
    }  // namespace glider
}  // namespace ompl

// SPDX-License-Identifier: AGPL-3.0-or-later
// A sheet function built on first use after its parameters changed (an RBF solve), shared by
// the implicit functions that wrap Filters/Core sheets. Lock-free once built, so evaluation in
// vtkSMPTools loops stays parallel.
#pragma once

#include "dsm/Types.h"

#include <vtkObject.h>

#include <atomic>
#include <memory>
#include <mutex>

namespace dsm
{
namespace vtk
{
template <class Sheet>
class LazySheet
{
public:
  // Null (after reporting why on `owner`) when `build` rejects the parameters.
  template <class Build>
  const Sheet* Get(vtkObject* owner, vtkMTimeType mtime, Build build)
  {
    if (BuildTime_.load(std::memory_order_acquire) != mtime)
    {
      std::lock_guard<std::mutex> guard(Lock_);
      if (BuildTime_.load(std::memory_order_relaxed) != mtime)
      {
        Sheet_.reset();
        try
        {
          Sheet_ = build();
        }
        catch (const InputError& e)
        {
          vtkErrorWithObjectMacro(owner, << e.what());
        }
        BuildTime_.store(mtime, std::memory_order_release);
      }
    }
    return Sheet_.get();
  }

private:
  std::unique_ptr<Sheet> Sheet_;
  std::atomic<vtkMTimeType> BuildTime_{ 0 };
  std::mutex Lock_;
};
}
}

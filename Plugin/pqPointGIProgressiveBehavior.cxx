#include "pqPointGIProgressiveBehavior.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkPointGIFaults.h"
#include "vtkCommand.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"

//-----------------------------------------------------------------------------
pqPointGIProgressiveBehavior::pqPointGIProgressiveBehavior(QObject* parent)
  : QObject(parent)
{
  this->Timer.setSingleShot(true);
  QObject::connect(&this->Timer, &QTimer::timeout, this, &pqPointGIProgressiveBehavior::onTimeout);
}

//-----------------------------------------------------------------------------
void pqPointGIProgressiveBehavior::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::viewAdded, this,
    &pqPointGIProgressiveBehavior::onViewAdded);
  for (pqView* view : model->findItems<pqView*>())
  {
    this->onViewAdded(view);
  }
}

//-----------------------------------------------------------------------------
void pqPointGIProgressiveBehavior::shutdown()
{
  this->Timer.stop();
}

//-----------------------------------------------------------------------------
void pqPointGIProgressiveBehavior::onViewAdded(pqView* view)
{
  auto* rv = vtkSMRenderViewProxy::SafeDownCast(view ? view->getProxy() : nullptr);
  if (!rv)
  {
    return;
  }
  QObject::connect(view, &pqView::endRender, this, &pqPointGIProgressiveBehavior::onRenderEnded);
  if (vtkRenderWindowInteractor* iren = rv->GetInteractor())
  {
    iren->AddObserver(
      vtkCommand::StartInteractionEvent, this, &pqPointGIProgressiveBehavior::onStartInteraction);
    iren->AddObserver(
      vtkCommand::EndInteractionEvent, this, &pqPointGIProgressiveBehavior::onEndInteraction);
  }
}

//-----------------------------------------------------------------------------
int pqPointGIProgressiveBehavior::AccumulationPending(pqView* view)
{
  if (!view)
  {
    return 0;
  }
  for (pqRepresentation* rep : view->getRepresentations())
  {
    vtkSMProxy* proxy = rep ? rep->getProxy() : nullptr;
    if (!proxy || !rep->isVisible() || !proxy->GetProperty("GIAccumulation"))
    {
      continue;
    }
    proxy->UpdatePropertyInformation(proxy->GetProperty("GIAccumulation"));
    if (const int state = vtkSMPropertyHelper(proxy, "GIAccumulation").GetAsInt(1))
    {
      return state; // one pass per view: one representation's answer is the view's
    }
  }
  return 0;
}

//-----------------------------------------------------------------------------
void pqPointGIProgressiveBehavior::onRenderEnded()
{
  pqView* view = qobject_cast<pqView*>(this->sender());
  // PGI_FAULT_PROGRESSIVE_CLIENT: a planted fault (vtkPointGIFaults.h): never render again.
  const int state =
    this->Interacting || vtkPointGIFaultActive("progressive-client") ? 0 : AccumulationPending(view);
  if (state != 0)
  {
    this->Next = view;
    // After the events waiting (a new interaction comes first); background work: later.
    this->Timer.start(state == 2 ? 250 : 0);
  }
}

//-----------------------------------------------------------------------------
void pqPointGIProgressiveBehavior::onTimeout()
{
  if (this->Next && !this->Interacting)
  {
    this->Next->render(); // a still render: the pass adds the next frame
  }
}

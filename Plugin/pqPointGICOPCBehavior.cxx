#include "pqPointGICOPCBehavior.h"

#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkPointGIFaults.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"

//-----------------------------------------------------------------------------
pqPointGICOPCBehavior::pqPointGICOPCBehavior(QObject* parent)
  : QObject(parent)
{
  this->Timer.setSingleShot(true);
  this->Timer.setInterval(500);
  QObject::connect(&this->Timer, &QTimer::timeout, this, &pqPointGICOPCBehavior::onPoll);
}

//-----------------------------------------------------------------------------
void pqPointGICOPCBehavior::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(
    model, &pqServerManagerModel::sourceAdded, this, &pqPointGICOPCBehavior::onSourceAdded);
  QObject::connect(model, &pqServerManagerModel::sourceRemoved, this, [this](pqPipelineSource* s) {
    this->Updated.remove(s);
    this->Settled.remove(s);
  });
  // A reader's first update comes with a render: look then, and again while one reads.
  QObject::connect(model, &pqServerManagerModel::viewAdded, this, [this](pqView* view) {
    QObject::connect(view, &pqView::endRender, this, &pqPointGICOPCBehavior::onPoll);
  });
  for (pqView* view : model->findItems<pqView*>())
  {
    QObject::connect(view, &pqView::endRender, this, &pqPointGICOPCBehavior::onPoll);
  }
}

//-----------------------------------------------------------------------------
void pqPointGICOPCBehavior::shutdown()
{
  this->Timer.stop();
}

//-----------------------------------------------------------------------------
void pqPointGICOPCBehavior::onSourceAdded(pqPipelineSource* source)
{
  vtkSMProxy* proxy = source ? source->getProxy() : nullptr;
  if (proxy && proxy->GetProperty("COPCFirstPoints") && proxy->GetProperty("COPCRefinementState"))
  {
    // A new LAS/LAZ reader, before its first update: coarse levels first.
    vtkSMPropertyHelper(proxy, "COPCFirstPoints").Set(FirstPoints);
    proxy->UpdateVTKObjects();
    // Each update (a first read, a new file, a refinement) may start a background read.
    QObject::connect(source, QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this, [this](pqPipelineSource* s) {
      this->Updated.insert(s);
      this->Settled.remove(s);
    });
  }
}

//-----------------------------------------------------------------------------
void pqPointGICOPCBehavior::onPoll()
{
  // PGI_FAULT_COPC_CLIENT: a planted fault (vtkPointGIFaults.h): never refine.
  if (vtkPointGIFaultActive("copc-client"))
  {
    return;
  }
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  bool reading = false;
  for (pqPipelineSource* source : model->findItems<pqPipelineSource*>())
  {
    auto* proxy = vtkSMSourceProxy::SafeDownCast(source ? source->getProxy() : nullptr);
    vtkSMProperty* state = proxy ? proxy->GetProperty("COPCRefinementState") : nullptr;
    if (!state || this->Settled.contains(source))
    {
      continue;
    }
    proxy->UpdatePropertyInformation(state);
    const int s = vtkSMPropertyHelper(proxy, "COPCRefinementState").GetAsInt();
    if (s == 2)
    {
      proxy->InvokeCommand("RefineCOPC"); // every level, on the next update
      proxy->MarkModified(proxy);
      source->updatePipeline();
      source->renderAllViews();
    }
    reading = reading || s == 1;
    if (s == 0 && this->Updated.contains(source))
    {
      this->Settled.insert(source); // nothing pending: not asked again until it updates
    }
  }
  if (reading && !this->Timer.isActive())
  {
    this->Timer.start(); // look again in half a second
  }
}

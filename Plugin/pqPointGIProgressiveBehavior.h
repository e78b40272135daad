/**
 * @class   pqPointGIProgressiveBehavior
 * @brief   ParaView client: renders a view again while its GI pass accumulates progressive frames.
 *
 * With "Progressive Frames" (GIProgressiveFrames) above 1, the "Point Cloud
 * GI" representation's pass adds one still frame to a running mean per render
 * (vtkPointGIPass::ProgressiveFrames). After each render of a render view this
 * behaviour (an auto-start of the plugin, loaded with it into the ParaView
 * client) asks the view's GI representations whether another still render
 * would add a frame (information property GIAccumulation) and, if so and the
 * user is not interacting, schedules one (pqView::render), until the mean is
 * complete: the picture refines by itself once the mouse is released, as
 * ParaView's OSPRay views do. Any change (camera, setting, data) restarts the
 * mean in the pass; an interactive render never accumulates.
 */
#ifndef pqPointGIProgressiveBehavior_h
#define pqPointGIProgressiveBehavior_h

#include <QObject>
#include <QPointer>
#include <QTimer>

class pqView;
class vtkObject;

class pqPointGIProgressiveBehavior : public QObject
{
  Q_OBJECT
public:
  explicit pqPointGIProgressiveBehavior(QObject* parent = nullptr);
  ~pqPointGIProgressiveBehavior() override = default;

  /// Auto-start entry points (paraview_plugin_add_auto_start).
  void startup();
  void shutdown();

  /// Whether another still render of `view` would refine a GI representation's picture:
  /// 0 no, 1 now, 2 once background work is done (GIAccumulation[1]).
  static int AccumulationPending(pqView* view);

private Q_SLOTS:
  void onViewAdded(pqView* view);
  void onRenderEnded();
  void onTimeout();

private:
  void onStartInteraction(vtkObject*, unsigned long, void*) { this->Interacting = true; }
  void onEndInteraction(vtkObject*, unsigned long, void*) { this->Interacting = false; }

  QTimer Timer;
  QPointer<pqView> Next;
  bool Interacting = false;
};

#endif

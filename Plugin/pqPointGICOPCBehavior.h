/**
 * @class   pqPointGICOPCBehavior
 * @brief   ParaView client: a COPC file's first picture from its coarse levels, refined by itself.
 *
 * The LAS/LAZ reader (vtkPointGILASReader) can output a COPC file's coarsest
 * levels at once and read the rest in the background (COPCFirstPoints). This
 * behaviour (an auto-start of the plugin, loaded with it into the ParaView
 * client) sets COPCFirstPoints to FirstPoints (1,000,000) on every LAS/LAZ
 * reader the GUI creates, so that File > Open of a large COPC file shows a
 * picture within seconds; then, after each render and twice a second while
 * some reader is still reading, it asks each reader how far it is (information
 * property COPCRefinementState) and, once the rest is read, invokes RefineCOPC, updates
 * the reader and renders the views that show it: the picture is refined with
 * every level while the user waits. A reader with nothing pending after an
 * update (whole, or refined) is not asked again until it updates again, so
 * renders cost no information round trip once every file is read. Scripts (pvpython, pvbatch) are not
 * touched: their readers read every level unless they set COPCFirstPoints.
 */
#ifndef pqPointGICOPCBehavior_h
#define pqPointGICOPCBehavior_h

#include <QObject>
#include <QSet>
#include <QTimer>

class pqPipelineSource;

class pqPointGICOPCBehavior : public QObject
{
  Q_OBJECT
public:
  explicit pqPointGICOPCBehavior(QObject* parent = nullptr);
  ~pqPointGICOPCBehavior() override = default;

  /// Auto-start entry points (paraview_plugin_add_auto_start).
  void startup();
  void shutdown();

  /// The COPCFirstPoints the GUI's readers get.
  static constexpr int FirstPoints = 1000000;

private Q_SLOTS:
  void onSourceAdded(pqPipelineSource* source);
  void onPoll();

private:
  QTimer Timer;
  QSet<pqPipelineSource*> Updated; ///< readers that have updated at least once
  QSet<pqPipelineSource*> Settled; ///< readers with nothing pending since their last update
};

#endif

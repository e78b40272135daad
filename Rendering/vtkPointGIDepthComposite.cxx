#include "vtkPointGIDepthComposite.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>

vtkStandardNewMacro(vtkPointGIDepthComposite);

//------------------------------------------------------------------------------
vtkPointGIDepthComposite::~vtkPointGIDepthComposite()
{
  this->ReleaseGraphicsResources(nullptr);
}

//------------------------------------------------------------------------------
void vtkPointGIDepthComposite::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Outputs.push_back(this->Depth);
  for (vtkTextureObject* t : this->Outputs)
  {
    if (t)
    {
      if (w)
      {
        t->ReleaseGraphicsResources(w);
      }
      t->Delete();
    }
  }
  this->Outputs.clear();
  this->Depth = nullptr;
  this->Local = std::vector<float>();
  this->Reduced = std::vector<float>();
  this->Texels = std::vector<float>();
  this->LocalDepth = std::vector<float>();
  this->ReducedDepth = std::vector<float>();
  this->Nearest = std::vector<char>();
}

//------------------------------------------------------------------------------
bool vtkPointGIDepthComposite::IsActive() const
{
  return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPointGIDepthComposite::GetOutput(int k) const
{
  return (k >= 0 && static_cast<size_t>(k) < this->Outputs.size()) ? this->Outputs[static_cast<size_t>(k)]
                                                                  : nullptr;
}

//------------------------------------------------------------------------------
namespace
{
bool Upload(vtkOpenGLRenderWindow* context, vtkTextureObject*& t, int w, int h, int comps,
  const float* data)
{
  if (!t)
  {
    t = vtkTextureObject::New();
    t->SetContext(context);
    t->SetMinificationFilter(vtkTextureObject::Nearest);
    t->SetMagnificationFilter(vtkTextureObject::Nearest);
    t->SetWrapS(vtkTextureObject::ClampToEdge);
    t->SetWrapT(vtkTextureObject::ClampToEdge);
  }
  if (static_cast<int>(t->GetWidth()) == w && static_cast<int>(t->GetHeight()) == h &&
    t->GetComponents() == comps && t->GetHandle() != 0)
  {
    t->Bind();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, comps == 4 ? GL_RGBA : GL_RED, GL_FLOAT, data);
    glBindTexture(GL_TEXTURE_2D, 0);
    return true;
  }
  return t->Create2DFromRaw(static_cast<unsigned int>(w), static_cast<unsigned int>(h), comps,
    VTK_FLOAT, const_cast<float*>(data));
}
}

//------------------------------------------------------------------------------
bool vtkPointGIDepthComposite::Composite(vtkOpenGLRenderWindow* context, vtkTextureObject* depth,
  const std::vector<vtkTextureObject*>& inputs, int w, int h, const std::vector<int>& channels)
{
  return this->ReduceDepth(context, depth, w, h) && this->CompositeTextures(context, inputs, channels);
}

//------------------------------------------------------------------------------
bool vtkPointGIDepthComposite::ReduceDepth(
  vtkOpenGLRenderWindow* context, vtkTextureObject* depth, int w, int h)
{
  this->LastBytes = 0.0;
  this->LastSeconds = 0.0;
  this->DepthReduced = false;
  if (!this->IsActive() || w <= 0 || h <= 0)
  {
    return false;
  }
  const auto t0 = std::chrono::steady_clock::now();
  this->Width = w;
  this->Height = h;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  this->LocalDepth.assign(n, 1.0f);
  this->ReducedDepth.resize(n);
  this->Nearest.assign(n, 0);
  if (depth && static_cast<int>(depth->GetWidth()) == w && static_cast<int>(depth->GetHeight()) == h)
  {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    depth->Bind();
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, this->LocalDepth.data());
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  if (!this->Controller->AllReduce(this->LocalDepth.data(), this->ReducedDepth.data(),
        static_cast<vtkIdType>(n), vtkCommunicator::MIN_OP))
  {
    return false;
  }
  this->LastBytes += 4.0 * static_cast<double>(n);
  for (size_t i = 0; i < n; ++i)
  {
    this->Nearest[i] = this->LocalDepth[i] < 1.0f && this->LocalDepth[i] <= this->ReducedDepth[i];
  }
  this->DepthReduced = Upload(context, this->Depth, w, h, 1, this->ReducedDepth.data());
  this->LastSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return this->DepthReduced;
}

//------------------------------------------------------------------------------
bool vtkPointGIDepthComposite::CompositeTextures(vtkOpenGLRenderWindow* context,
  const std::vector<vtkTextureObject*>& inputs, const std::vector<int>& channels)
{
  if (!this->DepthReduced)
  {
    return false;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const int w = this->Width;
  const int h = this->Height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  const size_t k = inputs.size();
  // Each input's channels (bit c: channel c; all four by default), packed one after another.
  std::vector<int> mask(k, 0xf);
  std::vector<size_t> offset(k + 1, 0);
  for (size_t t = 0; t < k; ++t)
  {
    mask[t] = t < channels.size() ? (channels[t] & 0xf) : 0xf;
    int bits = 0;
    for (int c = 0; c < 4; ++c)
    {
      bits += (mask[t] >> c) & 1;
    }
    offset[t + 1] = offset[t] + static_cast<size_t>(bits);
  }
  const size_t stride = offset[k] + 1; // the inputs' channels, then the count of nearest ranks
  this->Local.assign(stride * n, 0.0f);
  this->Reduced.resize(stride * n);
  std::vector<float>& texels = this->Texels; // kept: no per-frame allocation
  texels.resize(4 * n);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (size_t t = 0; t < k; ++t)
  {
    if (!inputs[t] || static_cast<int>(inputs[t]->GetWidth()) != w ||
      static_cast<int>(inputs[t]->GetHeight()) != h)
    {
      continue; // takes part with zeros
    }
    inputs[t]->Bind();
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, texels.data());
    for (size_t i = 0; i < n; ++i)
    {
      if (this->Nearest[i])
      {
        float* dst = &this->Local[stride * i + offset[t]];
        for (int c = 0; c < 4; ++c)
        {
          if ((mask[t] >> c) & 1)
          {
            *dst++ = texels[4 * i + static_cast<size_t>(c)];
          }
        }
      }
    }
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  for (size_t i = 0; i < n; ++i)
  {
    this->Local[stride * i + offset[k]] = this->Nearest[i] ? 1.0f : 0.0f;
  }
  if (!this->Controller->AllReduce(this->Local.data(), this->Reduced.data(),
        static_cast<vtkIdType>(stride * n), vtkCommunicator::SUM_OP))
  {
    return false;
  }
  this->LastBytes += 4.0 * static_cast<double>(n) * static_cast<double>(stride);
  if (this->Outputs.size() < k)
  {
    this->Outputs.resize(k, nullptr);
  }
  for (size_t t = 0; t < k; ++t)
  {
    for (size_t i = 0; i < n; ++i)
    {
      const float count = std::max(1.0f, this->Reduced[stride * i + offset[k]]);
      const float* src = &this->Reduced[stride * i + offset[t]];
      for (int c = 0; c < 4; ++c)
      {
        // Two ranks at exactly the same depth (a point on both): their mean. A channel
        // left out is 0.
        texels[4 * i + static_cast<size_t>(c)] = ((mask[t] >> c) & 1) ? *src++ / count : 0.0f;
      }
    }
    if (!Upload(context, this->Outputs[t], w, h, 4, texels.data()))
    {
      return false;
    }
  }
  this->LastSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

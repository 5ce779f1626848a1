#include "framework/dds/sertype.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "framework/dds/fragchain.h"

namespace cohort::dds {
namespace {

struct Sertype {
  ddsi_sertype c;  // first: Cyclone sees a pointer to it
  const MsgType* msg = nullptr;
  char* topic = nullptr;
  std::atomic<std::uint64_t> refused{0};
};
static_assert(std::is_standard_layout_v<Sertype>, "Sertype is cast from ddsi_sertype*");

struct Serdata {
  ddsi_serdata c;                   // first: Cyclone sees a pointer to it
  std::uint32_t size = 0;           // serialised size with the header (ddsi_serdata_size)
  std::vector<std::uint8_t> bytes;  // `size` bytes, zero-padded to a multiple of 4
};
static_assert(std::is_standard_layout_v<Serdata>, "Serdata is cast from ddsi_serdata*");

const std::uint8_t kHeaderOnly[4] = {0x00, 0x01, 0x00, 0x00};  // CDR_LE, no options

Sertype* sertype_of(const ddsi_sertype* t) {
  return reinterpret_cast<Sertype*>(const_cast<ddsi_sertype*>(t));
}
Serdata* serdata_of(const ddsi_serdata* d) {
  return reinterpret_cast<Serdata*>(const_cast<ddsi_serdata*>(d));
}

std::size_t align4(std::size_t n) {
  return (n + 3) & ~std::size_t{3};
}

Serdata* new_serdata(const ddsi_sertype* t, ddsi_serdata_kind kind) {
  auto* d = new Serdata();
  ddsi_serdata_init(&d->c, t, kind);
  d->c.hash = t->serdata_basehash;  // keyless: every sample is the one instance
  return d;
}

void set_bytes(Serdata& d, const std::uint8_t* p, std::size_t n) {
  d.bytes.assign(align4(n), 0);
  if (n) std::memcpy(d.bytes.data(), p, n);
  d.size = static_cast<std::uint32_t>(n);
}

/// Pads an encoding to a multiple of 4 and records the padding in the header's options, as
/// XCDR1 asks.
void pad_encoding(std::vector<std::uint8_t>& bytes) {
  const std::size_t pad = align4(bytes.size()) - bytes.size();
  bytes.insert(bytes.end(), pad, 0);
  bytes[3] = static_cast<std::uint8_t>((bytes[3] & ~3u) | pad);
}

/// A received sample: kept only with a header cohort decodes; refusals are counted.
ddsi_serdata* accept_received(const ddsi_sertype* t, Serdata* d, std::size_t copied) {
  if (d->c.kind == SDK_DATA && (copied != d->size || !accepted_header(d->bytes.data(), d->size))) {
    sertype_of(t)->refused.fetch_add(1, std::memory_order_relaxed);
    delete d;
    return nullptr;
  }
  return &d->c;
}

// --- serdata ops ------------------------------------------------------------------------------

bool sd_eqkey(const ddsi_serdata*, const ddsi_serdata*) {
  return true;  // keyless
}

std::uint32_t sd_get_size(const ddsi_serdata* d) {
  return serdata_of(d)->size;
}

void sd_free(ddsi_serdata* d) {
  delete serdata_of(d);
}

ddsi_serdata* sd_from_ser(const ddsi_sertype* t, ddsi_serdata_kind kind, const nn_rdata* chain,
                          std::size_t size) {
  Serdata* d = new_serdata(t, kind);
  d->bytes.assign(align4(size), 0);
  d->size = static_cast<std::uint32_t>(size);
  const std::size_t copied = cohort_dds_copy_fragchain(chain, size, d->bytes.data());
  return accept_received(t, d, copied);
}

ddsi_serdata* sd_from_ser_iov(const ddsi_sertype* t, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                              const ddsrt_iovec_t* iov, std::size_t size) {
  Serdata* d = new_serdata(t, kind);
  d->bytes.assign(align4(size), 0);
  d->size = static_cast<std::uint32_t>(size);
  std::size_t copied = 0;
  for (ddsrt_msg_iovlen_t i = 0; i < niov && copied < size; ++i) {
    const std::size_t n = iov[i].iov_len < size - copied ? iov[i].iov_len : size - copied;
    std::memcpy(d->bytes.data() + copied, iov[i].iov_base, n);
    copied += n;
  }
  return accept_received(t, d, copied);
}

ddsi_serdata* sd_from_keyhash(const ddsi_sertype* t, const ddsi_keyhash*) {
  Serdata* d = new_serdata(t, SDK_KEY);
  set_bytes(*d, kHeaderOnly, sizeof kHeaderOnly);
  return &d->c;
}

ddsi_serdata* sd_from_sample(const ddsi_sertype* t, ddsi_serdata_kind kind, const void* sample) {
  const Sertype* st = sertype_of(t);
  if (kind == SDK_DATA && !st->msg) return nullptr;  // a bytes-only sertype writes with dds_writecdr
  Serdata* d = new_serdata(t, kind);
  if (kind == SDK_DATA) {
    st->msg->encode_cdr(sample, d->bytes);
    pad_encoding(d->bytes);
    d->size = static_cast<std::uint32_t>(d->bytes.size());
  } else {
    set_bytes(*d, kHeaderOnly, sizeof kHeaderOnly);
  }
  return &d->c;
}

void sd_to_ser(const ddsi_serdata* d, std::size_t off, std::size_t sz, void* buf) {
  std::memcpy(buf, serdata_of(d)->bytes.data() + off, sz);
}

ddsi_serdata* sd_to_ser_ref(const ddsi_serdata* d, std::size_t off, std::size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = serdata_of(d)->bytes.data() + off;
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void sd_to_ser_unref(ddsi_serdata* d, const ddsrt_iovec_t*) {
  ddsi_serdata_unref(d);
}

bool sd_to_sample(const ddsi_serdata* d, void* sample, void**, void*) {
  const Serdata* s = serdata_of(d);
  const Sertype* st = sertype_of(d->type);
  if (d->kind != SDK_DATA || !st->msg) return false;
  return st->msg->decode_cdr(s->bytes.data(), s->size, sample);
}

ddsi_serdata* sd_to_untyped(const ddsi_serdata* d) {
  Serdata* u = new_serdata(d->type, SDK_KEY);
  set_bytes(*u, kHeaderOnly, sizeof kHeaderOnly);
  return &u->c;
}

bool sd_untyped_to_sample(const ddsi_sertype*, const ddsi_serdata*, void*, void**, void*) {
  return true;  // keyless: no key fields to fill
}

std::size_t sd_print(const ddsi_sertype* t, const ddsi_serdata* d, char* buf, std::size_t size) {
  const int n = std::snprintf(buf, size, "%s: %u bytes of CDR", t->type_name, serdata_of(d)->size);
  return n < 0 ? 0 : static_cast<std::size_t>(n);
}

void sd_get_keyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) {
  std::memset(buf->value, 0, sizeof buf->value);
}

const ddsi_serdata_ops& serdata_ops() {
  static const ddsi_serdata_ops ops = [] {
    ddsi_serdata_ops o;
    std::memset(&o, 0, sizeof o);
    o.eqkey = sd_eqkey;
    o.get_size = sd_get_size;
    o.from_ser = sd_from_ser;
    o.from_ser_iov = sd_from_ser_iov;
    o.from_keyhash = sd_from_keyhash;
    o.from_sample = sd_from_sample;
    o.to_ser = sd_to_ser;
    o.to_ser_ref = sd_to_ser_ref;
    o.to_ser_unref = sd_to_ser_unref;
    o.to_sample = sd_to_sample;
    o.to_untyped = sd_to_untyped;
    o.untyped_to_sample = sd_untyped_to_sample;
    o.free = sd_free;
    o.print = sd_print;
    o.get_keyhash = sd_get_keyhash;
    return o;
  }();
  return ops;
}

// --- sertype ops ------------------------------------------------------------------------------

void st_free(ddsi_sertype* t) {
  Sertype* st = sertype_of(t);
  ddsi_sertype_fini(t);
  std::free(st->topic);
  delete st;
}

void st_zero_samples(const ddsi_sertype* t, void* samples, std::size_t count) {
  const MsgType* msg = sertype_of(t)->msg;
  if (!msg) return;
  const auto blank = msg->make_slot(msg);
  for (std::size_t i = 0; i < count; ++i) msg->copy(blank->data, static_cast<char*>(samples) + i * msg->size);
}

void st_realloc_samples(void** ptrs, const ddsi_sertype* t, void* old, std::size_t oldcount,
                        std::size_t count) {
  const MsgType* msg = sertype_of(t)->msg;
  const std::size_t size = msg ? msg->size : 1;
  char* mem = static_cast<char*>(std::realloc(old, size * (count ? count : 1)));
  if (!mem) std::abort();  // as Cyclone does when memory runs out
  if (count > oldcount) st_zero_samples(t, mem + size * oldcount, count - oldcount);
  if (ptrs)
    for (std::size_t i = 0; i < count; ++i) ptrs[i] = mem + i * size;
}

void st_free_samples(const ddsi_sertype*, void** ptrs, std::size_t, dds_free_op_t op) {
  if (op & DDS_FREE_ALL_BIT) std::free(ptrs[0]);  // messages own no memory of their own
}

bool st_equal(const ddsi_sertype* a, const ddsi_sertype* b) {
  const Sertype* x = sertype_of(a);
  const Sertype* y = sertype_of(b);
  return x->msg == y->msg && std::strcmp(x->topic, y->topic) == 0;
}

std::uint32_t st_hash(const ddsi_sertype* t) {
  std::uint32_t h = 2166136261u;
  for (const char* c = sertype_of(t)->topic; *c; ++c) h = (h ^ static_cast<unsigned char>(*c)) * 16777619u;
  return h;
}

std::vector<std::uint8_t> encode(const ddsi_sertype* t, const void* sample) {
  std::vector<std::uint8_t> bytes;
  sertype_of(t)->msg->encode_cdr(sample, bytes);
  pad_encoding(bytes);
  return bytes;
}

std::size_t st_get_serialized_size(const ddsi_sertype* t, const void* sample) {
  if (!sertype_of(t)->msg) return SIZE_MAX;
  return encode(t, sample).size();
}

bool st_serialize_into(const ddsi_sertype* t, const void* sample, void* dst, std::size_t dst_size) {
  if (!sertype_of(t)->msg) return false;
  const std::vector<std::uint8_t> bytes = encode(t, sample);
  if (bytes.size() > dst_size) return false;
  std::memcpy(dst, bytes.data(), bytes.size());
  return true;
}

const ddsi_sertype_ops& sertype_ops() {
  static const ddsi_sertype_ops ops = [] {
    ddsi_sertype_ops o;
    std::memset(&o, 0, sizeof o);
    o.version = ddsi_sertype_v0;
    o.free = st_free;
    o.zero_samples = st_zero_samples;
    o.realloc_samples = st_realloc_samples;
    o.free_samples = st_free_samples;
    o.equal = st_equal;
    o.hash = st_hash;
    o.get_serialized_size = st_get_serialized_size;
    o.serialize_into = st_serialize_into;
    return o;
  }();
  return ops;
}

}  // namespace

ddsi_sertype* new_sertype(const std::string& type_name, const MsgType* msg, const std::string& topic) {
  auto* st = new Sertype();
  std::memset(&st->c, 0, sizeof st->c);
  st->msg = msg;
  st->topic = strdup(topic.c_str());
  ddsi_sertype_init_flags(&st->c, type_name.c_str(), &sertype_ops(), &serdata_ops(),
                          DDSI_SERTYPE_FLAG_TOPICKIND_NO_KEY);
  st->c.allowed_data_representation = DDS_DATA_REPRESENTATION_FLAG_XCDR1;
  return &st->c;
}

ddsi_serdata* serdata_from_bytes(const ddsi_sertype* type, const std::uint8_t* bytes, std::size_t size) {
  Serdata* d = new_serdata(type, SDK_DATA);
  set_bytes(*d, bytes, size);
  return &d->c;
}

SerializedView serdata_bytes(const ddsi_serdata* d) {
  const Serdata* s = serdata_of(d);
  return {s->bytes.data(), s->size};
}

std::uint64_t refused_samples(const ddsi_sertype* type) {
  return sertype_of(type)->refused.load(std::memory_order_relaxed);
}

bool accepted_header(const std::uint8_t* bytes, std::size_t size) {
  return size >= 4 && bytes[0] == 0x00 && bytes[1] == 0x01;
}

}  // namespace cohort::dds

#!/usr/bin/env python3
# How far the 8-bit normals every host uploads (the web page's included) are from the 16-bit ones (docs/web.md,
# "Limits"): the angle between each 16-bit normal and its 8-bit rounding, and the Lambert term's difference under a
# low light. Usage: ./treps build samples/astronaut-strokes --bits 16 --normal N16.png
#                   scripts/web-normal-bits.py N16.png        (needs numpy; a small PNG reader of its own)
import sys
import zlib,struct,numpy as np,math
def read(p):
    b=open(p,'rb').read(); i=8; idat=b''
    while i<len(b):
        n,t=struct.unpack('>I4s',b[i:i+8]); d=b[i+8:i+8+n]; i+=12+n
        if t==b'IHDR': w,h,bd,ct=struct.unpack('>IIBB',d[:10])
        elif t==b'IDAT': idat+=d
    ch={0:1,2:3,6:4}[ct]; bpp=ch*bd//8; rb=w*bpp
    raw=zlib.decompress(idat); out=np.zeros((h,rb),np.uint8); prev=np.zeros(rb,np.int32)
    for y in range(h):
        f=raw[y*(rb+1)]; r=np.frombuffer(raw,np.uint8,rb,y*(rb+1)+1).astype(np.int32)
        if f==0: cur=r
        elif f==2: cur=(r+prev)&255
        else:
            cur=np.zeros(rb,np.int32); rl=r.tolist(); pl=prev.tolist(); c=[0]*rb
            for x in range(rb):
                a=c[x-bpp] if x>=bpp else 0
                if f==1: c[x]=(rl[x]+a)&255
                elif f==3: c[x]=(rl[x]+((a+pl[x])>>1))&255
                else:
                    bb=pl[x]; cc=pl[x-bpp] if x>=bpp else 0; pp=a+bb-cc; pa=abs(pp-a); pb=abs(pp-bb); pc=abs(pp-cc)
                    pr=a if pa<=pb and pa<=pc else (bb if pb<=pc else cc); c[x]=(rl[x]+pr)&255
            cur=np.array(c,np.int32)
        out[y]=cur; prev=cur
    if bd==16: return (out.reshape(h,w*ch,2)[:,:,0].astype(np.uint32)<<8|out.reshape(h,w*ch,2)[:,:,1]).reshape(h,w,ch)
    return out.reshape(h,w,ch)
a=read(sys.argv[1]); print(a.dtype,a.shape,a.max())
n=a.astype(np.float64)/65535*2-1
n/=np.linalg.norm(n,axis=2,keepdims=True)
q=np.round((n*0.5+0.5)*255)/255*2-1
qn=q/np.linalg.norm(q,axis=2,keepdims=True)
ang=np.degrees(np.arccos(np.clip((n*qn).sum(2),-1,1)))
print('8-bit normal error deg: mean %.3f p99 %.3f max %.3f'%(ang.mean(),np.percentile(ang,99),ang.max()))
for el in (10,30):
    l=np.array([math.cos(math.radians(el)),0,math.sin(math.radians(el))])
    d=np.abs(np.clip(n@l,0,None)-np.clip(qn@l,0,None))*255
    print('light at %d deg: diffuse term difference mean %.3f levels, max %.2f, share > 1 level %.3f%%, > 2 levels %.4f%%'%(el,d.mean(),d.max(),(d>1).mean()*100,(d>2).mean()*100))

#!/usr/bin/env python3
# How far the 8-bit normals every host uploads (the web page's included) are from the 16-bit ones (docs/web.md,
# "Limits"): the angle between each 16-bit normal and its 8-bit rounding, and the Lambert term's difference under a
# low light. Usage: ./treps build samples/astronaut-strokes --bits 16 --normal N16.png
#                   scripts/web-normal-bits.py N16.png        (needs numpy; a small PNG reader of its own)
#        scripts/web-normal-bits.py --dome          (a smooth analytic dome instead: where rounding bands rather than speckles)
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
def dome(w=1024,h=768,tilt=20):
    # smooth varnish over a broad low dome: the normals turn slowly (at most `tilt` degrees), as 16-bit texels
    ys,xs=np.mgrid[0:h,0:w]; r2=((xs+0.5-w/2)**2+(ys+0.5-h/2)**2)/(0.5*w)**2
    k=math.tan(math.radians(tilt)); gx=-k*(xs+0.5-w/2)/(0.5*w); gy=k*(ys+0.5-h/2)/(0.5*w)
    nn=np.stack([-gx,gy,np.ones_like(gx)],-1); nn/=np.linalg.norm(nn,axis=-1,keepdims=True)
    return np.round((nn*0.5+0.5)*65535).astype(np.uint32)
# a PNG of 16-bit normals, or --dome for a smooth analytic one
a=dome() if sys.argv[1]=='--dome' else read(sys.argv[1]); print(a.dtype,a.shape,a.max())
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
# The highlights (issue 23: "16-bit normals where 8 bits are not enough"): the specular terms of lit.glsl with the
# texel values as the GPU reads them, 16-bit against 8-bit, in output levels (0..255), under the defaults' light
# (0.3, 0.3, 0.6) and viewer (0.5, 0.5, 2.0) over the canvas: Blinn-Phong at specular 0.5 and q 32, 128, 512, and the
# varnish coat (gloss 0.6, Beckmann m 0.06, its normals a 5x5 binomial blur of taps 2 texels apart, as lit.glsl).
H,W=n.shape[:2]; aspect=H/W
ys,xs=np.mgrid[0:H,0:W]
p=np.stack([(xs+0.5)/W,(1-(ys+0.5)/H)*aspect,np.zeros((H,W))],-1)
def unit(a): return a/np.linalg.norm(a,axis=-1,keepdims=True)
l=unit(np.array([0.3,(1-0.3)*aspect,0.6])-p); v=unit(np.array([0.5,(1-0.5)*aspect,2.0])-p); hv=unit(l+v)
t16=(a.astype(np.float64)/65535)[:,:,:3]; t8=np.round(t16*255)/255
def normal(t): return unit(t*2-1)
def report(name,x16,x8):
    d=np.abs(x16-x8)*255
    print('%s: mean %.3f levels, p99 %.2f, max %.2f, share > 1 level %.3f%%, > 8 levels %.4f%%'%(name,d.mean(),np.percentile(d,99),d.max(),(d>1).mean()*100,(d>8).mean()*100))
for q in (32,128,512):
    s16=[0.5*np.clip((normal(t)*hv).sum(-1),0,None)**q*((normal(t)*l).sum(-1)>0) for t in (t16,t8)]
    report('Blinn-Phong q %d'%q,np.clip(s16[0],0,1),np.clip(s16[1],0,1))
def blur(t,step=2):
    w=np.array([1,4,6,4,1],np.float64); out=np.zeros_like(t); tp=np.pad(t,((2*step,2*step),(2*step,2*step),(0,0)),mode='edge')
    for j in range(5):
        for i in range(5): out+=w[i]*w[j]*tp[j*step:j*step+H,i*step:i*step+W]
    return out/256
def lobe(nn,m=0.06):
    nl=(nn*l).sum(-1); nh=np.maximum((nn*hv).sum(-1),1e-4); nv=np.maximum((nn*v).sum(-1),1e-4); vh=np.maximum((v*hv).sum(-1),1e-4)
    c2=nh*nh; d=np.exp(-(1-c2)/(c2*m*m))/(math.pi*m*m*c2*c2); f=0.04+0.96*(1-vh)**5; g=np.minimum(1,np.minimum(2*nh*nv/vh,2*nh*nl/vh))
    return np.where(nl>0,d*f*g/(4*nv),0)
report('varnish coat (gloss 0.6, m 0.06)',np.clip(0.6*lobe(normal(blur(t16))),0,1),np.clip(0.6*lobe(normal(blur(t8))),0,1))
report('varnish coat, unblurred normals',np.clip(0.6*lobe(normal(t16)),0,1),np.clip(0.6*lobe(normal(t8)),0,1))

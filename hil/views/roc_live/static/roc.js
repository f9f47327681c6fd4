var Ie=globalThis,je=Ie.ShadowRoot&&(Ie.ShadyCSS===void 0||Ie.ShadyCSS.nativeShadow)&&"adoptedStyleSheets"in Document.prototype&&"replace"in CSSStyleSheet.prototype,Or=Symbol(),ro=new WeakMap,_e=class{constructor(e,t,o){if(this._$cssResult$=!0,o!==Or)throw Error("CSSResult is not constructable. Use `unsafeCSS` or `css` instead.");this.cssText=e,this.t=t}get styleSheet(){let e=this.o,t=this.t;if(je&&e===void 0){let o=t!==void 0&&t.length===1;o&&(e=ro.get(t)),e===void 0&&((this.o=e=new CSSStyleSheet).replaceSync(this.cssText),o&&ro.set(t,e))}return e}toString(){return this.cssText}},x=a=>new _e(typeof a=="string"?a:a+"",void 0,Or),p=(a,...e)=>{let t=a.length===1?a[0]:e.reduce((o,r,i)=>o+(l=>{if(l._$cssResult$===!0)return l.cssText;if(typeof l=="number")return l;throw Error("Value passed to 'css' function must be a 'css' function result: "+l+". Use 'unsafeCSS' to pass non-literal values, but take care to ensure page security.")})(r)+a[i+1],a[0]);return new _e(t,a,Or)},oo=(a,e)=>{if(je)a.adoptedStyleSheets=e.map(t=>t instanceof CSSStyleSheet?t:t.styleSheet);else for(let t of e){let o=document.createElement("style"),r=Ie.litNonce;r!==void 0&&o.setAttribute("nonce",r),o.textContent=t.cssText,a.appendChild(o)}},zr=je?a=>a:a=>a instanceof CSSStyleSheet?(e=>{let t="";for(let o of e.cssRules)t+=o.cssText;return x(t)})(a):a;var{is:Vt,defineProperty:Ht,getOwnPropertyDescriptor:At,getOwnPropertyNames:Pt,getOwnPropertySymbols:Zt,getPrototypeOf:Dt}=Object,Ue=globalThis,to=Ue.trustedTypes,Tt=to?to.emptyScript:"",It=Ue.reactiveElementPolyfillSupport,$e=(a,e)=>a,Ee={toAttribute(a,e){switch(e){case Boolean:a=a?Tt:null;break;case Object:case Array:a=a==null?a:JSON.stringify(a)}return a},fromAttribute(a,e){let t=a;switch(e){case Boolean:t=a!==null;break;case Number:t=a===null?null:Number(a);break;case Object:case Array:try{t=JSON.parse(a)}catch{t=null}}return t}},Ne=(a,e)=>!Vt(a,e),ao={attribute:!0,type:String,converter:Ee,reflect:!1,useDefault:!1,hasChanged:Ne};Symbol.metadata??=Symbol("metadata"),Ue.litPropertyMetadata??=new WeakMap;var te=class extends HTMLElement{static addInitializer(e){this._$Ei(),(this.l??=[]).push(e)}static get observedAttributes(){return this.finalize(),this._$Eh&&[...this._$Eh.keys()]}static createProperty(e,t=ao){if(t.state&&(t.attribute=!1),this._$Ei(),this.prototype.hasOwnProperty(e)&&((t=Object.create(t)).wrapped=!0),this.elementProperties.set(e,t),!t.noAccessor){let o=Symbol(),r=this.getPropertyDescriptor(e,o,t);r!==void 0&&Ht(this.prototype,e,r)}}static getPropertyDescriptor(e,t,o){let{get:r,set:i}=At(this.prototype,e)??{get(){return this[t]},set(l){this[t]=l}};return{get:r,set(l){let u=r?.call(this);i?.call(this,l),this.requestUpdate(e,u,o)},configurable:!0,enumerable:!0}}static getPropertyOptions(e){return this.elementProperties.get(e)??ao}static _$Ei(){if(this.hasOwnProperty($e("elementProperties")))return;let e=Dt(this);e.finalize(),e.l!==void 0&&(this.l=[...e.l]),this.elementProperties=new Map(e.elementProperties)}static finalize(){if(this.hasOwnProperty($e("finalized")))return;if(this.finalized=!0,this._$Ei(),this.hasOwnProperty($e("properties"))){let t=this.properties,o=[...Pt(t),...Zt(t)];for(let r of o)this.createProperty(r,t[r])}let e=this[Symbol.metadata];if(e!==null){let t=litPropertyMetadata.get(e);if(t!==void 0)for(let[o,r]of t)this.elementProperties.set(o,r)}this._$Eh=new Map;for(let[t,o]of this.elementProperties){let r=this._$Eu(t,o);r!==void 0&&this._$Eh.set(r,t)}this.elementStyles=this.finalizeStyles(this.styles)}static finalizeStyles(e){let t=[];if(Array.isArray(e)){let o=new Set(e.flat(1/0).reverse());for(let r of o)t.unshift(zr(r))}else e!==void 0&&t.push(zr(e));return t}static _$Eu(e,t){let o=t.attribute;return o===!1?void 0:typeof o=="string"?o:typeof e=="string"?e.toLowerCase():void 0}constructor(){super(),this._$Ep=void 0,this.isUpdatePending=!1,this.hasUpdated=!1,this._$Em=null,this._$Ev()}_$Ev(){this._$ES=new Promise(e=>this.enableUpdating=e),this._$AL=new Map,this._$E_(),this.requestUpdate(),this.constructor.l?.forEach(e=>e(this))}addController(e){(this._$EO??=new Set).add(e),this.renderRoot!==void 0&&this.isConnected&&e.hostConnected?.()}removeController(e){this._$EO?.delete(e)}_$E_(){let e=new Map,t=this.constructor.elementProperties;for(let o of t.keys())this.hasOwnProperty(o)&&(e.set(o,this[o]),delete this[o]);e.size>0&&(this._$Ep=e)}createRenderRoot(){let e=this.shadowRoot??this.attachShadow(this.constructor.shadowRootOptions);return oo(e,this.constructor.elementStyles),e}connectedCallback(){this.renderRoot??=this.createRenderRoot(),this.enableUpdating(!0),this._$EO?.forEach(e=>e.hostConnected?.())}enableUpdating(e){}disconnectedCallback(){this._$EO?.forEach(e=>e.hostDisconnected?.())}attributeChangedCallback(e,t,o){this._$AK(e,o)}_$ET(e,t){let o=this.constructor.elementProperties.get(e),r=this.constructor._$Eu(e,o);if(r!==void 0&&o.reflect===!0){let i=(o.converter?.toAttribute!==void 0?o.converter:Ee).toAttribute(t,o.type);this._$Em=e,i==null?this.removeAttribute(r):this.setAttribute(r,i),this._$Em=null}}_$AK(e,t){let o=this.constructor,r=o._$Eh.get(e);if(r!==void 0&&this._$Em!==r){let i=o.getPropertyOptions(r),l=typeof i.converter=="function"?{fromAttribute:i.converter}:i.converter?.fromAttribute!==void 0?i.converter:Ee;this._$Em=r;let u=l.fromAttribute(t,i.type);this[r]=u??this._$Ej?.get(r)??u,this._$Em=null}}requestUpdate(e,t,o,r=!1,i){if(e!==void 0){let l=this.constructor;if(r===!1&&(i=this[e]),o??=l.getPropertyOptions(e),!((o.hasChanged??Ne)(i,t)||o.useDefault&&o.reflect&&i===this._$Ej?.get(e)&&!this.hasAttribute(l._$Eu(e,o))))return;this.C(e,t,o)}this.isUpdatePending===!1&&(this._$ES=this._$EP())}C(e,t,{useDefault:o,reflect:r,wrapped:i},l){o&&!(this._$Ej??=new Map).has(e)&&(this._$Ej.set(e,l??t??this[e]),i!==!0||l!==void 0)||(this._$AL.has(e)||(this.hasUpdated||o||(t=void 0),this._$AL.set(e,t)),r===!0&&this._$Em!==e&&(this._$Eq??=new Set).add(e))}async _$EP(){this.isUpdatePending=!0;try{await this._$ES}catch(t){Promise.reject(t)}let e=this.scheduleUpdate();return e!=null&&await e,!this.isUpdatePending}scheduleUpdate(){return this.performUpdate()}performUpdate(){if(!this.isUpdatePending)return;if(!this.hasUpdated){if(this.renderRoot??=this.createRenderRoot(),this._$Ep){for(let[r,i]of this._$Ep)this[r]=i;this._$Ep=void 0}let o=this.constructor.elementProperties;if(o.size>0)for(let[r,i]of o){let{wrapped:l}=i,u=this[r];l!==!0||this._$AL.has(r)||u===void 0||this.C(r,void 0,i,u)}}let e=!1,t=this._$AL;try{e=this.shouldUpdate(t),e?(this.willUpdate(t),this._$EO?.forEach(o=>o.hostUpdate?.()),this.update(t)):this._$EM()}catch(o){throw e=!1,this._$EM(),o}e&&this._$AE(t)}willUpdate(e){}_$AE(e){this._$EO?.forEach(t=>t.hostUpdated?.()),this.hasUpdated||(this.hasUpdated=!0,this.firstUpdated(e)),this.updated(e)}_$EM(){this._$AL=new Map,this.isUpdatePending=!1}get updateComplete(){return this.getUpdateComplete()}getUpdateComplete(){return this._$ES}shouldUpdate(e){return!0}update(e){this._$Eq&&=this._$Eq.forEach(t=>this._$ET(t,this[t])),this._$EM()}updated(e){}firstUpdated(e){}};te.elementStyles=[],te.shadowRootOptions={mode:"open"},te[$e("elementProperties")]=new Map,te[$e("finalized")]=new Map,It?.({ReactiveElement:te}),(Ue.reactiveElementVersions??=[]).push("2.1.2");var Tr=globalThis,io=a=>a,Re=Tr.trustedTypes,lo=Re?Re.createPolicy("lit-html",{createHTML:a=>a}):void 0,uo="$lit$",ce=`lit$${Math.random().toFixed(9).slice(2)}$`,vo="?"+ce,jt=`<${vo}>`,he=document,Be=()=>he.createComment(""),Me=a=>a===null||typeof a!="object"&&typeof a!="function",Ir=Array.isArray,Ut=a=>Ir(a)||typeof a?.[Symbol.iterator]=="function",Vr=`[ 	
\f\r]`,Se=/<(?:(!--|\/[^a-zA-Z])|(\/?[a-zA-Z][^>\s]*)|(\/?$))/g,no=/-->/g,so=/>/g,de=RegExp(`>|${Vr}(?:([^\\s"'>=/]+)(${Vr}*=${Vr}*(?:[^ 	
\f\r"'\`<>=]|("|')|))|$)`,"g"),co=/'/g,po=/"/g,bo=/^(?:script|style|textarea|title)$/i,jr=a=>(e,...t)=>({_$litType$:a,strings:e,values:t}),s=jr(1),c=jr(2),go=jr(3),ae=Symbol.for("lit-noChange"),g=Symbol.for("lit-nothing"),ho=new WeakMap,pe=he.createTreeWalker(he,129);function mo(a,e){if(!Ir(a)||!a.hasOwnProperty("raw"))throw Error("invalid template strings array");return lo!==void 0?lo.createHTML(e):e}var Nt=(a,e)=>{let t=a.length-1,o=[],r,i=e===2?"<svg>":e===3?"<math>":"",l=Se;for(let u=0;u<t;u++){let v=a[u],w,y,m=-1,f=0;for(;f<v.length&&(l.lastIndex=f,y=l.exec(v),y!==null);)f=l.lastIndex,l===Se?y[1]==="!--"?l=no:y[1]!==void 0?l=so:y[2]!==void 0?(bo.test(y[2])&&(r=RegExp("</"+y[2],"g")),l=de):y[3]!==void 0&&(l=de):l===de?y[0]===">"?(l=r??Se,m=-1):y[1]===void 0?m=-2:(m=l.lastIndex-y[2].length,w=y[1],l=y[3]===void 0?de:y[3]==='"'?po:co):l===po||l===co?l=de:l===no||l===so?l=Se:(l=de,r=void 0);let B=l===de&&a[u+1].startsWith("/>")?" ":"";i+=l===Se?v+jt:m>=0?(o.push(w),v.slice(0,m)+uo+v.slice(m)+ce+B):v+ce+(m===-2?u:B)}return[mo(a,i+(a[t]||"<?>")+(e===2?"</svg>":e===3?"</math>":"")),o]},Oe=class a{constructor({strings:e,_$litType$:t},o){let r;this.parts=[];let i=0,l=0,u=e.length-1,v=this.parts,[w,y]=Nt(e,t);if(this.el=a.createElement(w,o),pe.currentNode=this.el.content,t===2||t===3){let m=this.el.content.firstChild;m.replaceWith(...m.childNodes)}for(;(r=pe.nextNode())!==null&&v.length<u;){if(r.nodeType===1){if(r.hasAttributes())for(let m of r.getAttributeNames())if(m.endsWith(uo)){let f=y[l++],B=r.getAttribute(m).split(ce),U=/([.?@])?(.*)/.exec(f);v.push({type:1,index:i,name:U[2],strings:B,ctor:U[1]==="."?Ar:U[1]==="?"?Pr:U[1]==="@"?Zr:we}),r.removeAttribute(m)}else m.startsWith(ce)&&(v.push({type:6,index:i}),r.removeAttribute(m));if(bo.test(r.tagName)){let m=r.textContent.split(ce),f=m.length-1;if(f>0){r.textContent=Re?Re.emptyScript:"";for(let B=0;B<f;B++)r.append(m[B],Be()),pe.nextNode(),v.push({type:2,index:++i});r.append(m[f],Be())}}}else if(r.nodeType===8)if(r.data===vo)v.push({type:2,index:i});else{let m=-1;for(;(m=r.data.indexOf(ce,m+1))!==-1;)v.push({type:7,index:i}),m+=ce.length-1}i++}}static createElement(e,t){let o=he.createElement("template");return o.innerHTML=e,o}};function fe(a,e,t=a,o){if(e===ae)return e;let r=o!==void 0?t._$Co?.[o]:t._$Cl,i=Me(e)?void 0:e._$litDirective$;return r?.constructor!==i&&(r?._$AO?.(!1),i===void 0?r=void 0:(r=new i(a),r._$AT(a,t,o)),o!==void 0?(t._$Co??=[])[o]=r:t._$Cl=r),r!==void 0&&(e=fe(a,r._$AS(a,e.values),r,o)),e}var Hr=class{constructor(e,t){this._$AV=[],this._$AN=void 0,this._$AD=e,this._$AM=t}get parentNode(){return this._$AM.parentNode}get _$AU(){return this._$AM._$AU}u(e){let{el:{content:t},parts:o}=this._$AD,r=(e?.creationScope??he).importNode(t,!0);pe.currentNode=r;let i=pe.nextNode(),l=0,u=0,v=o[0];for(;v!==void 0;){if(l===v.index){let w;v.type===2?w=new ze(i,i.nextSibling,this,e):v.type===1?w=new v.ctor(i,v.name,v.strings,this,e):v.type===6&&(w=new Dr(i,this,e)),this._$AV.push(w),v=o[++u]}l!==v?.index&&(i=pe.nextNode(),l++)}return pe.currentNode=he,r}p(e){let t=0;for(let o of this._$AV)o!==void 0&&(o.strings!==void 0?(o._$AI(e,o,t),t+=o.strings.length-2):o._$AI(e[t])),t++}},ze=class a{get _$AU(){return this._$AM?._$AU??this._$Cv}constructor(e,t,o,r){this.type=2,this._$AH=g,this._$AN=void 0,this._$AA=e,this._$AB=t,this._$AM=o,this.options=r,this._$Cv=r?.isConnected??!0}get parentNode(){let e=this._$AA.parentNode,t=this._$AM;return t!==void 0&&e?.nodeType===11&&(e=t.parentNode),e}get startNode(){return this._$AA}get endNode(){return this._$AB}_$AI(e,t=this){e=fe(this,e,t),Me(e)?e===g||e==null||e===""?(this._$AH!==g&&this._$AR(),this._$AH=g):e!==this._$AH&&e!==ae&&this._(e):e._$litType$!==void 0?this.$(e):e.nodeType!==void 0?this.T(e):Ut(e)?this.k(e):this._(e)}O(e){return this._$AA.parentNode.insertBefore(e,this._$AB)}T(e){this._$AH!==e&&(this._$AR(),this._$AH=this.O(e))}_(e){this._$AH!==g&&Me(this._$AH)?this._$AA.nextSibling.data=e:this.T(he.createTextNode(e)),this._$AH=e}$(e){let{values:t,_$litType$:o}=e,r=typeof o=="number"?this._$AC(e):(o.el===void 0&&(o.el=Oe.createElement(mo(o.h,o.h[0]),this.options)),o);if(this._$AH?._$AD===r)this._$AH.p(t);else{let i=new Hr(r,this),l=i.u(this.options);i.p(t),this.T(l),this._$AH=i}}_$AC(e){let t=ho.get(e.strings);return t===void 0&&ho.set(e.strings,t=new Oe(e)),t}k(e){Ir(this._$AH)||(this._$AH=[],this._$AR());let t=this._$AH,o,r=0;for(let i of e)r===t.length?t.push(o=new a(this.O(Be()),this.O(Be()),this,this.options)):o=t[r],o._$AI(i),r++;r<t.length&&(this._$AR(o&&o._$AB.nextSibling,r),t.length=r)}_$AR(e=this._$AA.nextSibling,t){for(this._$AP?.(!1,!0,t);e!==this._$AB;){let o=io(e).nextSibling;io(e).remove(),e=o}}setConnected(e){this._$AM===void 0&&(this._$Cv=e,this._$AP?.(e))}},we=class{get tagName(){return this.element.tagName}get _$AU(){return this._$AM._$AU}constructor(e,t,o,r,i){this.type=1,this._$AH=g,this._$AN=void 0,this.element=e,this.name=t,this._$AM=r,this.options=i,o.length>2||o[0]!==""||o[1]!==""?(this._$AH=Array(o.length-1).fill(new String),this.strings=o):this._$AH=g}_$AI(e,t=this,o,r){let i=this.strings,l=!1;if(i===void 0)e=fe(this,e,t,0),l=!Me(e)||e!==this._$AH&&e!==ae,l&&(this._$AH=e);else{let u=e,v,w;for(e=i[0],v=0;v<i.length-1;v++)w=fe(this,u[o+v],t,v),w===ae&&(w=this._$AH[v]),l||=!Me(w)||w!==this._$AH[v],w===g?e=g:e!==g&&(e+=(w??"")+i[v+1]),this._$AH[v]=w}l&&!r&&this.j(e)}j(e){e===g?this.element.removeAttribute(this.name):this.element.setAttribute(this.name,e??"")}},Ar=class extends we{constructor(){super(...arguments),this.type=3}j(e){this.element[this.name]=e===g?void 0:e}},Pr=class extends we{constructor(){super(...arguments),this.type=4}j(e){this.element.toggleAttribute(this.name,!!e&&e!==g)}},Zr=class extends we{constructor(e,t,o,r,i){super(e,t,o,r,i),this.type=5}_$AI(e,t=this){if((e=fe(this,e,t,0)??g)===ae)return;let o=this._$AH,r=e===g&&o!==g||e.capture!==o.capture||e.once!==o.once||e.passive!==o.passive,i=e!==g&&(o===g||r);r&&this.element.removeEventListener(this.name,this,o),i&&this.element.addEventListener(this.name,this,e),this._$AH=e}handleEvent(e){typeof this._$AH=="function"?this._$AH.call(this.options?.host??this.element,e):this._$AH.handleEvent(e)}},Dr=class{constructor(e,t,o){this.element=e,this.type=6,this._$AN=void 0,this._$AM=t,this.options=o}get _$AU(){return this._$AM._$AU}_$AI(e){fe(this,e)}};var Rt=Tr.litHtmlPolyfillSupport;Rt?.(Oe,ze),(Tr.litHtmlVersions??=[]).push("3.3.3");var fo=(a,e,t)=>{let o=t?.renderBefore??e,r=o._$litPart$;if(r===void 0){let i=t?.renderBefore??null;o._$litPart$=r=new ze(e.insertBefore(Be(),i),i,void 0,t??{})}return r._$AI(a),r};var Ur=globalThis,d=class extends te{constructor(){super(...arguments),this.renderOptions={host:this},this._$Do=void 0}createRenderRoot(){let e=super.createRenderRoot();return this.renderOptions.renderBefore??=e.firstChild,e}update(e){let t=this.render();this.hasUpdated||(this.renderOptions.isConnected=this.isConnected),super.update(e),this._$Do=fo(t,this.renderRoot,this.renderOptions)}connectedCallback(){super.connectedCallback(),this._$Do?.setConnected(!0)}disconnectedCallback(){super.disconnectedCallback(),this._$Do?.setConnected(!1)}render(){return ae}};d._$litElement$=!0,d.finalized=!0,Ur.litElementHydrateSupport?.({LitElement:d});var Ft=Ur.litElementPolyfillSupport;Ft?.({LitElement:d});(Ur.litElementVersions??=[]).push("4.2.2");var Wt={attribute:!0,type:String,converter:Ee,reflect:!1,hasChanged:Ne},qt=(a=Wt,e,t)=>{let{kind:o,metadata:r}=t,i=globalThis.litPropertyMetadata.get(r);if(i===void 0&&globalThis.litPropertyMetadata.set(r,i=new Map),o==="setter"&&((a=Object.create(a)).wrapped=!0),i.set(t.name,a),o==="accessor"){let{name:l}=t;return{set(u){let v=e.get.call(this);e.set.call(this,u),this.requestUpdate(l,v,a,!0,u)},init(u){return u!==void 0&&this.C(l,void 0,a,u),u}}}if(o==="setter"){let{name:l}=t;return function(u){let v=this[l];e.call(this,u),this.requestUpdate(l,v,a,!0,u)}}throw Error("Unsupported decorator location: "+o)};function n(a){return(e,t)=>typeof t=="object"?qt(a,e,t):((o,r,i)=>{let l=r.hasOwnProperty(i);return r.constructor.createProperty(i,o),l?Object.getOwnPropertyDescriptor(r,i):void 0})(a,e,t)}function Fe(a){return n({...a,state:!0,attribute:!1})}var ye=(a,e,t)=>(t.configurable=!0,t.enumerable=!0,Reflect.decorate&&typeof e!="object"&&Object.defineProperty(a,e,t),t);function wo(a){return(e,t)=>{let{slot:o,selector:r}=a??{},i="slot"+(o?`[name=${o}]`:":not([name])");return ye(e,t,{get(){let l=this.renderRoot?.querySelector(i),u=l?.assignedElements(a)??[];return r===void 0?u:u.filter(v=>v.matches(r))}})}}var yo={ATTRIBUTE:1,CHILD:2,PROPERTY:3,BOOLEAN_ATTRIBUTE:4,EVENT:5,ELEMENT:6},Co=a=>(...e)=>({_$litDirective$:a,values:e}),We=class{constructor(e){}get _$AU(){return this._$AM._$AU}_$AT(e,t,o){this._$Ct=e,this._$AM=t,this._$Ci=o}_$AS(e,t){return this.update(e,t)}update(e,t){return this.render(...t)}};var $=Co(class extends We{constructor(a){if(super(a),a.type!==yo.ATTRIBUTE||a.name!=="class"||a.strings?.length>2)throw Error("`classMap()` can only be used in the `class` attribute and must be the only part in the attribute.")}render(a){return" "+Object.keys(a).filter(e=>a[e]).join(" ")+" "}update(a,[e]){if(this.st===void 0){this.st=new Set,a.strings!==void 0&&(this.nt=new Set(a.strings.join(" ").split(/\s/).filter(o=>o!=="")));for(let o in e)e[o]&&!this.nt?.has(o)&&this.st.add(o);return this.render(e)}let t=a.element.classList;for(let o of this.st)o in e||(t.remove(o),this.st.delete(o));for(let o in e){let r=!!e[o];r===this.st.has(o)||this.nt?.has(o)||(r?(t.add(o),this.st.add(o)):(t.remove(o),this.st.delete(o)))}return ae}});var xo=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

* {
  box-sizing: border-box;
}

.wrapper {
  height: var(--app-components-topbar-touch-target-size);
  padding: 0px var(--app-components-topbar-margin-global);
  user-select: none;

  width: 100%;
  display: flex;
  align-items: center;
  justify-content: space-between;
}

.wrapper:not(.inactive) {
    background: var(--container-global-color, #fcfcfc);
    box-shadow: var(--shadow-flat);
  }

.wrapper.tall {
    height: var(--app-components-topbar-touch-target-tall);
  }

.group {
  display: flex;
  align-items: center;
}

.group.right {
    justify-content: flex-end;
    flex-grow: 1;
  }

.settings .group.left > * {
    margin-right: 0;
    margin-left: 0;
  }

.group.left .title {
      padding-right: var(--app-components-topbar-label-spacing);
    }

.inactive .group.left {
    padding-left: var(--app-components-topbar-padding-left-small);
  }

.group.left .menu-button {
    margin-right: 0;
    margin-left: 0;
  }

.wide:is(.group.left .menu-button) {
      margin-left: 8px;
      margin-right: 8px;
    }

.group .app-icon {
    padding-right: var(--app-components-topbar-label-spacing);
    width: var(--app-components-topbar-icon-size);
    height: var(--app-components-topbar-icon-size);
    box-sizing: content-box;
    color: var(--element-neutral-color);
  }

.alert-container {
  display: flex;
  flex-grow: 1;
  gap: var(--app-components-topbar-label-spacing);
  align-items: center;
  justify-content: right;
}

.title {
  color: var(--element-active-color, #1a1a1a);
  font-family: var(--font-family-main);
  font-weight: var(--global-typography-ui-body-font-weight);
  font-size: var(--global-typography-ui-body-font-size);
  line-height: var(--global-typography-ui-body-line-height);
  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.page-name {
  color: var(--element-active-color, #1a1a1a);
  font-family: var(--font-family-main);
  font-weight: var(--font-weight-bold);
  font-size: var(--global-typography-ui-body-active-font-size);
  line-height: var(--global-typography-ui-body-active-line-height);
  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.left-more-button {
  display: none;
}

.divider {
  width: 1px;
  height: var(--ui-components-divider-height-small);
  background: var(--border-divider-color);
}
`;var ko=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

* {
  box-sizing: border-box;
}

.wrapper {
  background: transparent;
  position: relative;
  min-height: var(--ui-components-button-touch-target-size);
  min-width: var(--ui-components-button-touch-target-size);
  padding: 0;

  appearance: none;
  border: none;
  display: flex;
  flex-direction: column;
  align-items: center;
  justify-content: center;
}

.wrapper .visible-wrapper {
    position: relative;
    height: var(--ui-components-icon-button-visual-target-size);
    width: var(--ui-components-icon-button-visual-target-size);
    border-radius: var(--ui-components-button-border-radius-top-left)
      var(--ui-components-button-border-radius-top-right)
      var(--ui-components-button-border-radius-bottom-right)
      var(--ui-components-button-border-radius-bottom-left);
    display: flex;
    align-items: center;
    justify-content: center;
  }

.wrapper.corner-left {
    align-items: flex-end;
    padding-right: 0;
  }

.wrapper.corner-left .visible-wrapper {
      width: calc(
        var(--ui-components-icon-button-visual-target-size) +
          var(--ui-components-icon-button-padding-right)
      );
      border-top-right-radius: 0;
      border-bottom-right-radius: 0;
    }

.wrapper.corner-right {
    align-items: flex-start;
    padding-left: 0;
  }

.wrapper.corner-right .visible-wrapper {
      width: calc(
        var(--ui-components-icon-button-visual-target-size) +
          var(--ui-components-icon-button-padding-left)
      );
      border-top-left-radius: 0;
      border-bottom-left-radius: 0;
    }

.wrapper.corner-left.corner-right .visible-wrapper {
      width: var(--ui-components-button-touch-target-size);
    }

.wrapper.wide .visible-wrapper {
    width: var(--ui-components-button-touch-target-size);
  }

.wrapper .icon {
    width: var(--ui-components-icon-button-icon-size);
    height: var(--ui-components-icon-button-icon-size);
  }

.wrapper .progress-spinner {
    position: absolute;
    top: 0;
    left: 0;
    width: 100%;
    height: 100%;
    display: flex;
    align-items: center;
    justify-content: center;
  }

.wrapper.has-label {
    padding: var(--ui-components-icon-button-padding-vertical) 0;
  }

.wrapper .label {
    font-family: var(--font-family-main);
    font-weight: var(--font-weight-regular);
    font-size: var(--global-typography-ui-label-font-size);
    line-height: var(--global-typography-ui-label-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
  }

.wrapper.variant-normal {
            cursor: pointer;
}

.wrapper.variant-normal:focus {
            outline: none;
}

.wrapper.variant-normal .visible-wrapper {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

.wrapper.variant-normal.activated .visible-wrapper {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

.wrapper.variant-normal:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.variant-normal:active .visible-wrapper {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

.wrapper.variant-normal:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.variant-normal:disabled .visible-wrapper {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.wrapper.variant-normal.disabled .visible-wrapper {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.wrapper.variant-normal:disabled {
            cursor: not-allowed;
}

.wrapper.variant-normal.disabled {
            cursor: not-allowed;
}

.wrapper.variant-normal {
    color: var(--on-normal-neutral-color);
}

.wrapper.variant-normal.active-color {
      color: var(--on-normal-active-color);
    }

.wrapper.variant-normal.activated .visible-wrapper {
      border-color: var(--normal-pressed-border-color);
      background-color: var(--normal-pressed-background-color);
    }

.wrapper.variant-flat {
            cursor: pointer;
}

.wrapper.variant-flat:focus {
            outline: none;
}

.wrapper.variant-flat .visible-wrapper {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.wrapper.variant-flat.activated .visible-wrapper {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

.wrapper.variant-flat:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.variant-flat:active .visible-wrapper {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

.wrapper.variant-flat:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.variant-flat:disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper.variant-flat.disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper.variant-flat:disabled {
            cursor: not-allowed;
}

.wrapper.variant-flat.disabled {
            cursor: not-allowed;
}

.wrapper.variant-flat {
    color: var(--on-flat-neutral-color);
}

.wrapper.variant-flat.active-color {
      color: var(--on-flat-active-color);
    }

.wrapper.variant-raised {
            cursor: pointer;
}

.wrapper.variant-raised:focus {
            outline: none;
}

.wrapper.variant-raised .visible-wrapper {
            border-color: var(--raised-enabled-border-color);
            background-color: var(--raised-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--raised-enabled-border-color);
            --base-background-color: var(--raised-enabled-background-color);
}

.wrapper.variant-raised.activated .visible-wrapper {
            border-color: var(--raised-activated-border-color);
            background-color: var(--raised-activated-background-color);
            --base-border-color: var(--raised-activated-border-color);
            --base-background-color: var(--raised-activated-background-color);
}

@media (hover:hover) {

.wrapper.variant-raised:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--raised-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--raised-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.variant-raised:active .visible-wrapper {
            border-color: var(--raised-pressed-border-color);
            background-color: var(--raised-pressed-background-color);
}

.wrapper.variant-raised:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.variant-raised:disabled .visible-wrapper {
            border-color: var(--raised-disabled-border-color);
            background-color: var(--raised-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-raised-disabled-color) !important;
}

.wrapper.variant-raised.disabled .visible-wrapper {
            border-color: var(--raised-disabled-border-color);
            background-color: var(--raised-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-raised-disabled-color) !important;
}

.wrapper.variant-raised:disabled {
            cursor: not-allowed;
}

.wrapper.variant-raised.disabled {
            cursor: not-allowed;
}

.wrapper.variant-raised {
    color: var(--on-raised-active-color);
}

.wrapper.variant-raised.active-color {
      color: var(--on-raised-active-color);
    }

.wrapper.variant-integration {
            cursor: pointer;
}

.wrapper.variant-integration:focus {
            outline: none;
}

.wrapper.variant-integration .visible-wrapper {
            border-color: var(--integration-normal-enabled-border-color);
            background-color: var(--integration-normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--integration-normal-enabled-border-color);
            --base-background-color: var(--integration-normal-enabled-background-color);
}

.wrapper.variant-integration.activated .visible-wrapper {
            border-color: var(--integration-normal-activated-border-color);
            background-color: var(--integration-normal-activated-background-color);
            --base-border-color: var(--integration-normal-activated-border-color);
            --base-background-color: var(--integration-normal-activated-background-color);
}

@media (hover:hover) {

.wrapper.variant-integration:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--integration-normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--integration-normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.variant-integration:active .visible-wrapper {
            border-color: var(--integration-normal-pressed-border-color);
            background-color: var(--integration-normal-pressed-background-color);
}

.wrapper.variant-integration:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.variant-integration:disabled .visible-wrapper {
            border-color: var(--integration-normal-disabled-border-color);
            background-color: var(--integration-normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--integration-on-normal-disabled-color) !important;
}

.wrapper.variant-integration.disabled .visible-wrapper {
            border-color: var(--integration-normal-disabled-border-color);
            background-color: var(--integration-normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--integration-on-normal-disabled-color) !important;
}

.wrapper.variant-integration:disabled {
            cursor: not-allowed;
}

.wrapper.variant-integration.disabled {
            cursor: not-allowed;
}

.wrapper.variant-integration {
    color: var(--integration-on-normal-neutral-color);
}

.wrapper.variant-integration .visible-wrapper {
      border: 0;
    }
`;var h=a=>(e,t)=>{if(t!==void 0)t.addInitializer(()=>{customElements.get(a)||customElements.define(a,e)});else{if(customElements.get(a))return;customElements.define(a,e)}};var Gt=Object.defineProperty,Kt=Object.getOwnPropertyDescriptor,Q=(a,e,t,o)=>{for(var r=o>1?void 0:o?Kt(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Gt(e,t,r),r};var N=class extends d{constructor(){super(...arguments),this.variant="normal",this.activated=!1,this.cornerLeft=!1,this.cornerRight=!1,this.activeColor=!1,this.wide=!1,this.disabled=!1,this.progress=void 0,this.hasLabel=!1}get progressSpinner(){if(this.progress===void 0)return g;if(this.progress===100)return s`<div class="progress-spinner">
        <svg
          width="40"
          height="40"
          viewBox="0 0 40 40"
          fill="none"
          xmlns="http://www.w3.org/2000/svg"
        >
          <circle
            cx="20"
            cy="20"
            r="18"
            stroke="#325B9A"
            stroke-width="4"
            fill="none"
          />
        </svg>
      </div>`;let a=this.progress*.95*3.6*Math.PI/180,e=20+18*Math.sin(a),t=20-18*Math.cos(a),o=a>Math.PI?1:0;return s`<div class="progress-spinner">
      <svg
        width="40"
        height="40"
        viewBox="0 0 40 40"
        fill="none"
        xmlns="http://www.w3.org/2000/svg"
      >
        <circle
          cx="20"
          cy="20"
          r="18"
          stroke="var(--container-backdrop-color)"
          stroke-width="4"
          fill="none"
        />
        <path
          d="M18 2 A18 18 0 ${o} 1 ${e} ${t}"
          stroke="var(--instrument-enhanced-secondary-color)"
          stroke-width="4"
          stroke-linecap="round"
        />
      </svg>
    </div>`}render(){return s`
      <button
        class=${$({wrapper:!0,["variant-"+this.variant]:!0,activated:this.activated,"corner-left":this.cornerLeft,"corner-right":this.cornerRight,"active-color":this.activeColor,"has-label":this.hasLabel,wide:this.wide,progress:this.progress!==void 0})}
        ?disabled=${this.disabled}
        part="wrapper"
      >
        ${this.progress!==void 0?this.progressSpinner:g}
        <div class="visible-wrapper" part="visible-wrapper">
          <div class="icon" part="icon">
            <slot></slot>
          </div>
        </div>
        ${this.hasLabel?s`<div class="label" part="label">
              <slot name="label"></slot>
            </div>`:g}
      </button>
    `}};N.styles=x(ko);Q([n({type:String})],N.prototype,"variant",2);Q([n({type:Boolean})],N.prototype,"activated",2);Q([n({type:Boolean})],N.prototype,"cornerLeft",2);Q([n({type:Boolean})],N.prototype,"cornerRight",2);Q([n({type:Boolean})],N.prototype,"activeColor",2);Q([n({type:Boolean})],N.prototype,"wide",2);Q([n({type:Boolean})],N.prototype,"disabled",2);Q([n({type:Number})],N.prototype,"progress",2);Q([n({type:Boolean})],N.prototype,"hasLabel",2);N=Q([h("obc-icon-button")],N);var Lo=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

:host {
  padding: 0;
}

* {
  box-sizing: border-box;
}

.clock {
  display: flex;
  align-items: center;
  color: var(--element-active-color);
  text-align: center;
  gap: var(--app-components-clock-digit-spacing);
  font-family: var(--font-family-main);
  font-weight: var(--global-typography-ui-button-font-weight);
  font-size: var(--global-typography-ui-button-font-size);
  line-height: var(--global-typography-ui-button-line-height);
  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.integration-bar-mode .clock {
  color: var(--integration-on-normal-active-color);
}

.blink {
  display: none;
}

@keyframes ticks {
  from {
    opacity: 1;
  }

  50% {
    opacity: 0;
  }

  to {
    opacity: 1;
  }
}

.ticks {
  width: var(--app-components-clock-colon-size);
  height: 100%;
  display: flex;
  flex-direction: column;
  align-items: center;
  justify-content: center;
  gap: var(--app-components-clock-colon-spacing);
}

.ticks.animate {
    animation: ticks 1s linear infinite;
  }

.blink .ticks {
    width: 16px;
    padding: 0;
  }

.ticks .tick {
    width: 100%;
    height: 100%;
    width: calc(var(--app-components-clock-colon-size) + 1px);
    height: calc(var(--app-components-clock-colon-size) + 1px);
    border-radius: 100%;
    background-color: var(--element-active-color);
  }

.integration-bar-mode .ticks .tick {
  background-color: var(--integration-on-normal-active-color);
}

.blink-wrapper {
  display: none;
  height: var(--app-components-clock-touch-target);
  width: 24px;
  align-items: center;
  justify-content: center;
}

.timezone {
  color: var(--element-neutral-color);
  text-align: center;

  font-family: var(--font-family-main);

  font-weight: var(--global-typography-ui-body-font-weight);

  font-size: var(--global-typography-ui-body-font-size);

  line-height: var(--global-typography-ui-body-line-height);

  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.integration-bar-mode .timezone {
  color: var(--integration-on-normal-active-color);
}

.date {
  text-align: center;
  color: var(--element-active-color);
  font-family: var(--font-family-main);
  font-weight: var(--global-typography-ui-body-font-weight);
  font-size: var(--global-typography-ui-body-font-size);
  line-height: var(--global-typography-ui-body-line-height);
  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.integration-bar-mode .date {
  color: var(--integration-on-normal-active-color);
}

.wrapper {
  user-select: none;
  display: flex;
  align-items: center;
  padding: 0 var(--app-components-clock-margin-horizontal);
  appearance: none;
  border: none;
  background: none;
  height: var(--app-components-clock-touch-target);
}

.wrapper:not(.no-click) {
            cursor: pointer;
}

.wrapper:not(.no-click):focus {
            outline: none;
}

.wrapper:not(.no-click) .visible-wrapper {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.wrapper.activated:not(.no-click) .visible-wrapper {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

.wrapper:not(.no-click):hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper:not(.no-click):active .visible-wrapper {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

.wrapper:not(.no-click):focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper:not(.no-click):disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper.disabled:not(.no-click) .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper:not(.no-click):disabled {
            cursor: not-allowed;
}

.wrapper.disabled:not(.no-click) {
            cursor: not-allowed;
}

.wrapper.selected {
            cursor: pointer;
}

.wrapper.selected:focus {
            outline: none;
}

.wrapper.selected .visible-wrapper {
            border-color: var(--amplified-enabled-border-color);
            background-color: var(--amplified-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--amplified-enabled-border-color);
            --base-background-color: var(--amplified-enabled-background-color);
}

.wrapper.selected.activated .visible-wrapper {
            border-color: var(--amplified-activated-border-color);
            background-color: var(--amplified-activated-background-color);
            --base-border-color: var(--amplified-activated-border-color);
            --base-background-color: var(--amplified-activated-background-color);
}

@media (hover:hover) {

.wrapper.selected:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--amplified-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--amplified-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.selected:active .visible-wrapper {
            border-color: var(--amplified-pressed-border-color);
            background-color: var(--amplified-pressed-background-color);
}

.wrapper.selected:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.selected:disabled .visible-wrapper {
            border-color: var(--amplified-disabled-border-color);
            background-color: var(--amplified-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-amplified-disabled-color) !important;
}

.wrapper.selected.disabled .visible-wrapper {
            border-color: var(--amplified-disabled-border-color);
            background-color: var(--amplified-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-amplified-disabled-color) !important;
}

.wrapper.selected:disabled {
            cursor: not-allowed;
}

.wrapper.selected.disabled {
            cursor: not-allowed;
}

.wrapper.double {
    height: var(--app-components-clock-touch-target-size-double);
  }

.visible-wrapper {
  display: flex;
  align-items: center;
  border-radius: var(--app-components-clock-border-radius);
  padding: 0 var(--app-components-clock-padding-horizontal);
  height: var(--app-components-clock-visual-target);
  gap: var(--app-components-clock-label-spacing);
  border: 1px solid transparent;
}

.double .visible-wrapper {
    flex-direction: column;
    height: 48px;
    gap: 0;
  }

.divider {
  width: 1px;
  height: 16px;
  background-color: var(--border-divider-color);
}

.integration-bar-mode .divider {
  background-color: var(--integration-border-outline);
}

.double .divider {
  display: none;
}

.row {
  display: flex;
  align-items: center;
  justify-content: center;
  gap: var(--app-components-clock-label-spacing);
}
`;var $o=Symbol.for(""),Yt=a=>{if(a?.r===$o)return a?._$litStatic$};var Ce=(a,...e)=>({_$litStatic$:e.reduce((t,o,r)=>t+(i=>{if(i._$litStatic$!==void 0)return i._$litStatic$;throw Error(`Value passed to 'literal' function must be a 'literal' result: ${i}. Use 'unsafeStatic' to pass non-literal values, but
            take care to ensure page security.`)})(o)+a[r+1],a[0]),r:$o}),_o=new Map,Nr=a=>(e,...t)=>{let o=t.length,r,i,l=[],u=[],v,w=0,y=!1;for(;w<o;){for(v=e[w];w<o&&(i=t[w],(r=Yt(i))!==void 0);)v+=r+e[++w],y=!0;w!==o&&u.push(i),l.push(v),w++}if(w===o&&l.push(e[o]),y){let m=l.join("$$lit$$");(e=_o.get(m))===void 0&&(l.raw=l,_o.set(m,e=l)),t=u}return a(e,...t)},T=Nr(s),Ql=Nr(c),en=Nr(go);var Jt=Object.defineProperty,Xt=Object.getOwnPropertyDescriptor,H=(a,e,t,o)=>{for(var r=o>1?void 0:o?Xt(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Jt(e,t,r),r},O=class extends d{constructor(){super(...arguments),this.showSeconds=!1,this.showDate=!1,this.showTimezone=!1,this.timeZoneOffsetHours=0,this.isClickable=!0,this.showYear=!1,this.showWeekday=!1,this.locale="en-GB",this.hour12=!1,this.selected=!1,this.double=!1,this.activated=!1,this.integrationBarMode=!1,this.blinkOnlyBreakpointPx=0}get timezoneString(){return this.timeZoneOffsetHours===0?"UTC":this.timeZoneOffsetHours>0?`UTC+${this.timeZoneOffsetHours}`:`UTC-${-this.timeZoneOffsetHours}`}_dateString(a){let e={month:"short",day:"numeric",weekday:this.showWeekday?"short":void 0,year:this.showYear?"numeric":void 0,timeZone:"UTC"};return a.toLocaleDateString(this.locale,e).replace(/,/g,"").replace(/\./g,"")}_ampm(a){return this.hour12?a<12?" AM":" PM":""}render(){let a=new Date(this.date);a.setUTCHours(a.getUTCHours()+this.timeZoneOffsetHours);let e=a.getUTCHours(),t=a.getUTCMinutes(),o=this.hour12?e%12:e,r=o<10?`0${o}`:`${o}`,i=t<10?`0${t}`:`${t}`,l=a.getUTCSeconds(),u=l<10?`0${l}`:`${l}`,v=this._ampm(e),w=this._dateString(a),y=this.isClickable?Ce`button`:Ce`div`,m=T`<div class="ticks ${this.showSeconds?"":"animate"}">
      <span class="tick"></span><span class="tick"></span>
    </div>`,f=`@media (max-width: ${this.blinkOnlyBreakpointPx}px )`,B=T`<div class="clock">
        ${r}${m}${i}${this.showSeconds?T`${m}${u}`:""}${v}
      </div>

      ${this.showTimezone?T`<div class="timezone">${this.timezoneString}</div>`:null}`;return T`
      <style>
        ${f} {
          .wrapper {
            display: none !important;
          }
          .blink-wrapper {
            display: flex !important;
          }
        }
      </style>
      <${y} 
        class=${$({wrapper:!0,"no-click":!this.isClickable,selected:this.selected,double:this.double,"integration-bar-mode":this.integrationBarMode,activated:this.activated})}>
        <div class="visible-wrapper">
          ${this.double?T`<div class="row">${B}</div>`:B}
        ${this.showDate?T` <div class="divider"></div>
                <div class="date">${w}</div>`:g}
        ${this.double?T`</div>`:g}
        </div>
      </${y}>
      <div class=${$({"blink-wrapper":!0,clock:!0,blink:!0,"integration-bar-mode":this.integrationBarMode})}>
        <div class="ticks animate"><div class="tick"></div><div class="tick"></div></div>
      </div>
    `}};O.styles=x(Lo);H([n({type:String})],O.prototype,"date",2);H([n({type:Boolean})],O.prototype,"showSeconds",2);H([n({type:Boolean})],O.prototype,"showDate",2);H([n({type:Boolean})],O.prototype,"showTimezone",2);H([n({type:Number})],O.prototype,"timeZoneOffsetHours",2);H([n({type:Boolean,attribute:!1})],O.prototype,"isClickable",2);H([n({type:Boolean})],O.prototype,"showYear",2);H([n({type:Boolean})],O.prototype,"showWeekday",2);H([n({type:String})],O.prototype,"locale",2);H([n({type:Boolean})],O.prototype,"hour12",2);H([n({type:Boolean})],O.prototype,"selected",2);H([n({type:Boolean})],O.prototype,"double",2);H([n({type:Boolean})],O.prototype,"activated",2);H([n({type:Boolean})],O.prototype,"integrationBarMode",2);H([n({type:Number})],O.prototype,"blinkOnlyBreakpointPx",2);O=H([h("obc-clock")],O);var Eo=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }
:host {
  width: 1px;
  height: 24px;
  flex-shrink: 0;
  border-radius: 1px;
  background: var(--border-divider-color, rgba(0, 0, 0, 0.08));
}
`;var Qt=Object.getOwnPropertyDescriptor,ea=(a,e,t,o)=>{for(var r=o>1?void 0:o?Qt(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=l(r)||r);return r},Rr=class extends d{render(){return s``}};Rr.styles=x(Eo);Rr=ea([h("obc-divider")],Rr);var So=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

ol {
  padding: 0 var(--app-components-breadcrumbs-padding-horizontal);
  margin: 0;
  list-style-type: none;
  display: flex;
  user-select: none;
}

li {
  display: flex;
  align-items: center;
  color: var(--on-flat-neutral-color);
}

li .label-wrapper {
    color: var(--on-flat-neutral-color);
    font-family: var(--font-family-main);
    font-weight: var(--global-typography-ui-body-font-weight);
    font-size: var(--global-typography-ui-body-font-size);
    line-height: var(--global-typography-ui-body-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    display: flex;
    align-items: center;
    justify-content: center;
    height: var(--app-components-breadcrumb-item-touch-target-size);
    margin: 0;
    padding: 0;
    border: none;
    background: none;
  }

:is(li .label-wrapper):not(.active) {
            cursor: pointer;
}

:is(li .label-wrapper):not(.active):focus {
            outline: none;
}

:is(li .label-wrapper):not(.active) .visible-wrapper {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.activated:is(li .label-wrapper):not(.active) .visible-wrapper {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

:is(li .label-wrapper):not(.active):hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(li .label-wrapper):not(.active):active .visible-wrapper {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

:is(li .label-wrapper):not(.active):focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(li .label-wrapper):not(.active):disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.disabled:is(li .label-wrapper):not(.active) .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

:is(li .label-wrapper):not(.active):disabled {
            cursor: not-allowed;
}

.disabled:is(li .label-wrapper):not(.active) {
            cursor: not-allowed;
}

li .visible-wrapper {
    display: flex;
    height: var(--app-components-breadcrumb-item-visual-target-size);
    padding: 0 var(--app-components-breadcrumb-item-padding-horizontal);
    align-items: center;
    gap: var(--app-components-breadcrumb-item-label-spacing);
    border-radius: var(--app-components-breadcrumb-item-border-radius);
  }

li .active {
    font-family: var(--font-family-main);
    font-weight: var(--font-weight-bold);
    font-size: var(--global-typography-ui-body-active-font-size);
    line-height: var(--global-typography-ui-body-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--on-flat-active-color);
  }

.divider {
  display: flex;
  align-items: center;
  justify-content: center;
  width: var(--app-components-breadcrumb-item-chevron-container-size);
}

.divider .icon {
    display: block;
    width: var(--app-components-breadcrumb-item-icon-size);
    height: var(--app-components-breadcrumb-item-icon-size);
    flex-shrink: 0;
  }
`;var ra=Object.defineProperty,oa=Object.getOwnPropertyDescriptor,Bo=(a,e,t,o)=>{for(var r=o>1?void 0:o?oa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ra(e,t,r),r},qe=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M8.59009 7.41L10.0001 6L16.0001 12L10.0001 18L8.59009 16.59L13.1701 12L8.59009 7.41Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M8.59009 7.41L10.0001 6L16.0001 12L10.0001 18L8.59009 16.59L13.1701 12L8.59009 7.41Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};qe.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Bo([n({type:Boolean})],qe.prototype,"useCssColor",2);qe=Bo([h("obi-chevron-right-google")],qe);var ta=Object.defineProperty,aa=Object.getOwnPropertyDescriptor,Fr=(a,e,t,o)=>{for(var r=o>1?void 0:o?aa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ta(e,t,r),r},Ve=class extends d{constructor(){super(...arguments),this.items=[],this.iconOnly=!1}render(){return s`
      <nav aria-label="Breadcrumb" class="breadcrumb">
        <ol>
          ${this.items.map((a,e)=>{let t=e===this.items.length-1;return s`
              <li>
                ${e>0?s`<span class="divider">
                      <obi-chevron-right-google class="icon">
                      </obi-chevron-right-google>
                    </span>`:g}
                ${t?s` <div class="label-wrapper active">
                      <div class="visible-wrapper">
                        ${a.icon?a.icon():g}
                        ${this.iconOnly&&!t?g:s`<span class="label">${a.label}</span>`}
                      </div>
                    </div>`:s` <button
                      role="link"
                      @click=${()=>this.handleClick(a)}
                      class="label-wrapper"
                    >
                      <div class="visible-wrapper">
                        ${a.icon?a.icon():g}
                        ${this.iconOnly&&!t?g:s`<span class="label">${a.label}</span>`}
                      </div>
                    </button>`}
              </li>
            `})}
        </ol>
      </nav>
    `}handleClick(a){this.dispatchEvent(new CustomEvent("breadcrumb-click",{detail:a}))}};Ve.styles=x(So);Fr([n({attribute:!1})],Ve.prototype,"items",2);Fr([n({attribute:!1})],Ve.prototype,"iconOnly",2);Ve=Fr([h("obc-breadcrumb")],Ve);var ia=Object.defineProperty,la=Object.getOwnPropertyDescriptor,Mo=(a,e,t,o)=>{for(var r=o>1?void 0:o?la(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ia(e,t,r),r},Ge=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M3 13H21V11H3V13Z" fill="currentColor"/>
<path d="M3 18H21V16H3V18Z" fill="currentColor"/>
<path d="M3 6V8H21V6H3Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M3 13H21V11H3V13Z" style="fill: var(--element-active-color)"/>
<path d="M3 18H21V16H3V18Z" style="fill: var(--element-active-color)"/>
<path d="M3 6V8H21V6H3Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};Ge.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Mo([n({type:Boolean})],Ge.prototype,"useCssColor",2);Ge=Mo([h("obi-menu-iec")],Ge);var na=Object.defineProperty,sa=Object.getOwnPropertyDescriptor,Oo=(a,e,t,o)=>{for(var r=o>1?void 0:o?sa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&na(e,t,r),r},Ke=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M6 19H9V13H15V19H18V10L12 5.5L6 10V19ZM4 21V9L12 3L20 9V21H13V15H11V21H4Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M6 19H9V13H15V19H18V10L12 5.5L6 10V19ZM4 21V9L12 3L20 9V21H13V15H11V21H4Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};Ke.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Oo([n({type:Boolean})],Ke.prototype,"useCssColor",2);Ke=Oo([h("obi-home")],Ke);var ca=Object.defineProperty,da=Object.getOwnPropertyDescriptor,zo=(a,e,t,o)=>{for(var r=o>1?void 0:o?da(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ca(e,t,r),r},Ye=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M19 6.41L17.59 5L12 10.59L6.41 5L5 6.41L10.59 12L5 17.59L6.41 19L12 13.41L17.59 19L19 17.59L13.41 12L19 6.41Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M19 6.41L17.59 5L12 10.59L6.41 5L5 6.41L10.59 12L5 17.59L6.41 19L12 13.41L17.59 19L19 17.59L13.41 12L19 6.41Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};Ye.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;zo([n({type:Boolean})],Ye.prototype,"useCssColor",2);Ye=zo([h("obi-close-google")],Ye);var pa=Object.defineProperty,ha=Object.getOwnPropertyDescriptor,Vo=(a,e,t,o)=>{for(var r=o>1?void 0:o?ha(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&pa(e,t,r),r},Je=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M7.83 11H20V13H7.83L13.41 18.59L12 20L4 12L12 4L13.42 5.41L7.83 11Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M7.83 11H20V13H7.83L13.41 18.59L12 20L4 12L12 4L13.42 5.41L7.83 11Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};Je.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Vo([n({type:Boolean})],Je.prototype,"useCssColor",2);Je=Vo([h("obi-arrow-left-google")],Je);var ua=Object.defineProperty,va=Object.getOwnPropertyDescriptor,Ho=(a,e,t,o)=>{for(var r=o>1?void 0:o?va(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ua(e,t,r),r},Xe=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M12 4L10.59 5.41L16.17 11H4V13H16.17L10.59 18.59L12 20L20 12L12 4Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M12 4L10.59 5.41L16.17 11H4V13H16.17L10.59 18.59L12 20L20 12L12 4Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};Xe.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Ho([n({type:Boolean})],Xe.prototype,"useCssColor",2);Xe=Ho([h("obi-arrow-right-google")],Xe);var ba=Object.defineProperty,ga=Object.getOwnPropertyDescriptor,Ao=(a,e,t,o)=>{for(var r=o>1?void 0:o?ga(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ba(e,t,r),r},Qe=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M6.99976 11.9999C6.99976 10.6738 7.52654 9.40202 8.46422 8.46434C9.4019 7.52666 10.6737 6.99988 11.9998 6.99988C13.3258 6.99988 14.5976 7.52666 15.5353 8.46434L16.2424 9.17145L9.17133 16.2425L8.46422 15.5354C7.52654 14.5977 6.99976 13.326 6.99976 11.9999ZM9.87843 9.87856C9.31583 10.4412 8.99976 11.2042 8.99976 11.9999C8.99976 12.4516 9.10163 12.8928 9.29265 13.2928L13.2926 9.29277C12.8927 9.10175 12.4515 8.99988 11.9998 8.99988C11.2041 8.99988 10.441 9.31595 9.87843 9.87856Z" fill="currentColor"/>
<path d="M3.51447 19.0709L6.3429 16.2425L7.75711 17.6567L4.92869 20.4852L3.51447 19.0709Z" fill="currentColor"/>
<path d="M0.999756 10.9999H4.99976V12.9999H0.999756V10.9999Z" fill="currentColor"/>
<path d="M4.92874 3.51462L7.75717 6.34304L6.34295 7.75726L3.51453 4.92883L4.92874 3.51462Z" fill="currentColor"/>
<path d="M12.9998 0.999878V4.99988H10.9998V0.999878H12.9998Z" fill="currentColor"/>
<path d="M20.4851 4.92878L17.6567 7.75721L16.2425 6.343L19.0709 3.51457L20.4851 4.92878Z" fill="currentColor"/>
<path d="M20.1539 11C20.8 11 21.4154 11.088 22 11.253C19.5016 11.9515 17.6924 14.036 17.6924 16.5C17.6924 18.964 19.5016 21.0485 22 21.747C21.4154 21.912 20.8 22 20.1539 22C16.757 22 14 19.536 14 16.5C14 13.464 16.757 11 20.1539 11Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M6.99976 11.9999C6.99976 10.6738 7.52654 9.40202 8.46422 8.46434C9.4019 7.52666 10.6737 6.99988 11.9998 6.99988C13.3258 6.99988 14.5976 7.52666 15.5353 8.46434L16.2424 9.17145L9.17133 16.2425L8.46422 15.5354C7.52654 14.5977 6.99976 13.326 6.99976 11.9999ZM9.87843 9.87856C9.31583 10.4412 8.99976 11.2042 8.99976 11.9999C8.99976 12.4516 9.10163 12.8928 9.29265 13.2928L13.2926 9.29277C12.8927 9.10175 12.4515 8.99988 11.9998 8.99988C11.2041 8.99988 10.441 9.31595 9.87843 9.87856Z" style="fill: var(--element-active-color)"/>
<path d="M3.51447 19.0709L6.3429 16.2425L7.75711 17.6567L4.92869 20.4852L3.51447 19.0709Z" style="fill: var(--element-active-color)"/>
<path d="M0.999756 10.9999H4.99976V12.9999H0.999756V10.9999Z" style="fill: var(--element-active-color)"/>
<path d="M4.92874 3.51462L7.75717 6.34304L6.34295 7.75726L3.51453 4.92883L4.92874 3.51462Z" style="fill: var(--element-active-color)"/>
<path d="M12.9998 0.999878V4.99988H10.9998V0.999878H12.9998Z" style="fill: var(--element-active-color)"/>
<path d="M20.4851 4.92878L17.6567 7.75721L16.2425 6.343L19.0709 3.51457L20.4851 4.92878Z" style="fill: var(--element-active-color)"/>
<path d="M20.1539 11C20.8 11 21.4154 11.088 22 11.253C19.5016 11.9515 17.6924 14.036 17.6924 16.5C17.6924 18.964 19.5016 21.0485 22 21.747C21.4154 21.912 20.8 22 20.1539 22C16.757 22 14 19.536 14 16.5C14 13.464 16.757 11 20.1539 11Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};Qe.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Ao([n({type:Boolean})],Qe.prototype,"useCssColor",2);Qe=Ao([h("obi-palette-day-night-iec")],Qe);var ma=Object.defineProperty,fa=Object.getOwnPropertyDescriptor,Po=(a,e,t,o)=>{for(var r=o>1?void 0:o?fa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ma(e,t,r),r},er=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M4 8H8V4H4V8ZM10 20H14V16H10V20ZM4 20H8V16H4V20ZM4 14H8V10H4V14ZM10 14H14V10H10V14ZM16 4V8H20V4H16ZM10 8H14V4H10V8ZM16 14H20V10H16V14ZM16 20H20V16H16V20Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M4 8H8V4H4V8ZM10 20H14V16H10V20ZM4 20H8V16H4V20ZM4 14H8V10H4V14ZM10 14H14V10H10V14ZM16 4V8H20V4H16ZM10 8H14V4H10V8ZM16 14H20V10H16V14ZM16 20H20V16H16V20Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};er.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Po([n({type:Boolean})],er.prototype,"useCssColor",2);er=Po([h("obi-applications")],er);var wa=Object.defineProperty,ya=Object.getOwnPropertyDescriptor,Zo=(a,e,t,o)=>{for(var r=o>1?void 0:o?ya(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&wa(e,t,r),r},rr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M14 6C14 4.9 13.1 4 12 4C10.9 4 10 4.9 10 6C10 7.1 10.9 8 12 8C13.1 8 14 7.1 14 6Z" fill="currentColor"/>
<path d="M14 12C14 10.9 13.1 10 12 10C10.9 10 10 10.9 10 12C10 13.1 10.9 14 12 14C13.1 14 14 13.1 14 12Z" fill="currentColor"/>
<path d="M14 18C14 16.9 13.1 16 12 16C10.9 16 10 16.9 10 18C10 19.1 10.9 20 12 20C13.1 20 14 19.1 14 18Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M14 6C14 4.9 13.1 4 12 4C10.9 4 10 4.9 10 6C10 7.1 10.9 8 12 8C13.1 8 14 7.1 14 6Z" style="fill: var(--element-active-color)"/>
<path d="M14 12C14 10.9 13.1 10 12 10C10.9 10 10 10.9 10 12C10 13.1 10.9 14 12 14C13.1 14 14 13.1 14 12Z" style="fill: var(--element-active-color)"/>
<path d="M14 18C14 16.9 13.1 16 12 16C10.9 16 10 16.9 10 18C10 19.1 10.9 20 12 20C13.1 20 14 19.1 14 18Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};rr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Zo([n({type:Boolean})],rr.prototype,"useCssColor",2);rr=Zo([h("obi-more-vertical-google")],rr);var Ca=Object.defineProperty,xa=Object.getOwnPropertyDescriptor,Do=(a,e,t,o)=>{for(var r=o>1?void 0:o?xa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Ca(e,t,r),r},or=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M5.85 17.1C6.7 16.45 7.65 15.9375 8.7 15.5625C9.75 15.1875 10.85 15 12 15C13.15 15 14.25 15.1875 15.3 15.5625C16.35 15.9375 17.3 16.45 18.15 17.1C18.7333 16.4167 19.1875 15.6417 19.5125 14.775C19.8375 13.9083 20 12.9833 20 12C20 9.78333 19.2208 7.89583 17.6625 6.3375C16.1042 4.77917 14.2167 4 12 4C9.78333 4 7.89583 4.77917 6.3375 6.3375C4.77917 7.89583 4 9.78333 4 12C4 12.9833 4.1625 13.9083 4.4875 14.775C4.8125 15.6417 5.26667 16.4167 5.85 17.1ZM12 13C11.0167 13 10.1875 12.6625 9.5125 11.9875C8.8375 11.3125 8.5 10.4833 8.5 9.5C8.5 8.51667 8.8375 7.6875 9.5125 7.0125C10.1875 6.3375 11.0167 6 12 6C12.9833 6 13.8125 6.3375 14.4875 7.0125C15.1625 7.6875 15.5 8.51667 15.5 9.5C15.5 10.4833 15.1625 11.3125 14.4875 11.9875C13.8125 12.6625 12.9833 13 12 13ZM12 22C10.6167 22 9.31667 21.7375 8.1 21.2125C6.88333 20.6875 5.825 19.975 4.925 19.075C4.025 18.175 3.3125 17.1167 2.7875 15.9C2.2625 14.6833 2 13.3833 2 12C2 10.6167 2.2625 9.31667 2.7875 8.1C3.3125 6.88333 4.025 5.825 4.925 4.925C5.825 4.025 6.88333 3.3125 8.1 2.7875C9.31667 2.2625 10.6167 2 12 2C13.3833 2 14.6833 2.2625 15.9 2.7875C17.1167 3.3125 18.175 4.025 19.075 4.925C19.975 5.825 20.6875 6.88333 21.2125 8.1C21.7375 9.31667 22 10.6167 22 12C22 13.3833 21.7375 14.6833 21.2125 15.9C20.6875 17.1167 19.975 18.175 19.075 19.075C18.175 19.975 17.1167 20.6875 15.9 21.2125C14.6833 21.7375 13.3833 22 12 22Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M5.85 17.1C6.7 16.45 7.65 15.9375 8.7 15.5625C9.75 15.1875 10.85 15 12 15C13.15 15 14.25 15.1875 15.3 15.5625C16.35 15.9375 17.3 16.45 18.15 17.1C18.7333 16.4167 19.1875 15.6417 19.5125 14.775C19.8375 13.9083 20 12.9833 20 12C20 9.78333 19.2208 7.89583 17.6625 6.3375C16.1042 4.77917 14.2167 4 12 4C9.78333 4 7.89583 4.77917 6.3375 6.3375C4.77917 7.89583 4 9.78333 4 12C4 12.9833 4.1625 13.9083 4.4875 14.775C4.8125 15.6417 5.26667 16.4167 5.85 17.1ZM12 13C11.0167 13 10.1875 12.6625 9.5125 11.9875C8.8375 11.3125 8.5 10.4833 8.5 9.5C8.5 8.51667 8.8375 7.6875 9.5125 7.0125C10.1875 6.3375 11.0167 6 12 6C12.9833 6 13.8125 6.3375 14.4875 7.0125C15.1625 7.6875 15.5 8.51667 15.5 9.5C15.5 10.4833 15.1625 11.3125 14.4875 11.9875C13.8125 12.6625 12.9833 13 12 13ZM12 22C10.6167 22 9.31667 21.7375 8.1 21.2125C6.88333 20.6875 5.825 19.975 4.925 19.075C4.025 18.175 3.3125 17.1167 2.7875 15.9C2.2625 14.6833 2 13.3833 2 12C2 10.6167 2.2625 9.31667 2.7875 8.1C3.3125 6.88333 4.025 5.825 4.925 4.925C5.825 4.025 6.88333 3.3125 8.1 2.7875C9.31667 2.2625 10.6167 2 12 2C13.3833 2 14.6833 2.2625 15.9 2.7875C17.1167 3.3125 18.175 4.025 19.075 4.925C19.975 5.825 20.6875 6.88333 21.2125 8.1C21.7375 9.31667 22 10.6167 22 12C22 13.3833 21.7375 14.6833 21.2125 15.9C20.6875 17.1167 19.975 18.175 19.075 19.075C18.175 19.975 17.1167 20.6875 15.9 21.2125C14.6833 21.7375 13.3833 22 12 22Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};or.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Do([n({type:Boolean})],or.prototype,"useCssColor",2);or=Do([h("obi-user")],or);var ka=Object.defineProperty,La=Object.getOwnPropertyDescriptor,_=(a,e,t,o)=>{for(var r=o>1?void 0:o?La(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ka(e,t,r),r};var k=class extends d{constructor(){super(...arguments),this.appTitle="App",this.pageName="Page",this.menuButtonIcon="menu",this.menuButtonActivated=!1,this.dimmingButtonActivated=!1,this.appsButtonActivated=!1,this.leftMoreButtonActivated=!1,this.userButtonActivated=!1,this.userButtonDisabled=!1,this.tall=!1,this.wideMenuButton=!1,this.showAppsButton=!1,this.showDimmingButton=!1,this.showUserButton=!1,this.showClock=!1,this.showDate=!1,this.showAppIcon=!1,this.inactive=!1,this.appButtonBreakpointPx=500,this.dimmingButtonBreakpointPx=500,this.appTitleBreakpointPx=500,this.userButtonBreakpointPx=500,this.appIconBreakpointPx=500,this.settings=!1,this.breadcrumbItems=[],this.leftButtonEvent=null,this.leftButtonTimeout=null,this.isLeftButtonDown=!1,this.isEmergencyBrightness=!1}dimmingButtonClicked(){this.dispatchEvent(new CustomEvent("dimming-button-clicked"))}appsButtonClicked(){this.dispatchEvent(new CustomEvent("apps-button-clicked"))}leftMoreButtonClicked(){this.dispatchEvent(new CustomEvent("left-more-button-clicked"))}userButtonClicked(){this.dispatchEvent(new CustomEvent("user-button-clicked"))}leftButtonDown(a){this.leftButtonEvent=a,this.isLeftButtonDown=!0,this.leftButtonTimeout=setTimeout(()=>{this.leftButtonEvent=null,this.dispatchEvent(new CustomEvent("emergency-brightness-start")),this.isEmergencyBrightness=!0},500)}leftButtonUp(){this.leftButtonEvent&&(this.dispatchEvent(this.leftButtonEvent),this.leftButtonEvent=null),this.leftButtonTimeout&&(clearTimeout(this.leftButtonTimeout),this.leftButtonTimeout=null),this.isEmergencyBrightness&&(this.dispatchEvent(new CustomEvent("emergency-brightness-stop")),this.isEmergencyBrightness=!1),this.isLeftButtonDown=!1}leftButtonLeave(){this.isLeftButtonDown&&(this.leftButtonTimeout&&(clearInterval(this.leftButtonTimeout),this.leftButtonTimeout=null),this.isEmergencyBrightness&&(this.dispatchEvent(new CustomEvent("emergency-brightness-stop")),this.isEmergencyBrightness=!1),this.isLeftButtonDown=!1)}render(){let a=[];this.settings?(a.push(s`<div class="menu-button">
          <obc-icon-button
            variant="flat"
            @pointerdown=${()=>this.leftButtonDown(new CustomEvent("close"))}
            @pointerup=${()=>this.leftButtonUp()}
            @pointerleave=${()=>this.leftButtonLeave()}
          >
            <obi-close-google></obi-close-google>
          </obc-icon-button>
        </div>`),a.push(s`<div class="divider"></div>`),a.push(s`<obc-icon-button
          variant="flat"
          @click=${()=>this.dispatchEvent(new CustomEvent("back"))}
        >
          <obi-arrow-left-google></obi-arrow-left-google>
        </obc-icon-button>`),a.push(s`<div class="title">${this.appTitle}</div>`),a.push(s`<obc-breadcrumb
          .items=${this.breadcrumbItems}
          @breadcrumb-click=${t=>this.dispatchEvent(new CustomEvent("breadcrumb-click",{detail:t.detail}))}
        ></obc-breadcrumb>`)):(this.inactive||a.push(s`<div class="menu-button ${this.wideMenuButton?"wide":null}">
            <obc-icon-button
              variant="flat"
              @pointerdown=${()=>this.leftButtonDown(new CustomEvent("menu-button-clicked"))}
              @pointerup=${()=>this.leftButtonUp()}
              @pointerleave=${()=>this.leftButtonLeave()}
              ?activated=${this.menuButtonActivated}
            >
              ${this.menuButtonIcon==="menu"?s`<obi-menu-iec></obi-menu-iec>`:s`<obi-home></obi-home>`}
            </obc-icon-button>
          </div>`),this.showAppIcon&&a.push(s`<div class="app-icon"><slot name="app-icon"></slot></div>`),a.push(s`<div class="title">${this.appTitle}</div>`),a.push(s`<div class="page-name">${this.pageName}</div>`),a.push(s`<slot name="command-button"></slot>`));let e=Math.max(this.appButtonBreakpointPx,this.dimmingButtonBreakpointPx);return s`
      <style>
                @media (max-width: ${e}px) {
                  .left-more-button {
                    display: revert !important;
        import { customElement } from '../../decorator.js';
                  }

                  .group.left > * {
                    margin-right: 4px;
                    margin-left: 4px;
                  }
                }

                @media (max-width: ${this.appButtonBreakpointPx}px) {
                  .apps-button {
                    display: none;
                  }
                }

                @media (max-width: ${this.dimmingButtonBreakpointPx}px) {
                  .dimming-button {
                    display: none;
                  }
                }

                @media (max-width: ${this.appTitleBreakpointPx}px) {
                  .title {
                    display: none;
                  }
                }

                @media (max-width: ${this.userButtonBreakpointPx}px) {
                  .user-button {
                    display: none;
                  }
                }

                @media (max-width: ${this.appIconBreakpointPx}px) {
                  .app-icon {
                    display: none;
                  }
                }
      </style>
      <nav
        class=${$({wrapper:!0,inactive:this.inactive,settings:this.settings,tall:this.tall})}
        role="menubar"
      >
        <div class="left group">${a}</div>
        <div class="right group">
          <div class="alert-container">
            <slot name="alerts"></slot>
          </div>
          ${this.showDimmingButton&&!this.inactive?s`<obc-icon-button
                class="dimming-button"
                part="dimming-button"
                variant="flat"
                @click=${this.dimmingButtonClicked}
                ?activated=${this.dimmingButtonActivated}
              >
                <obi-palette-day-night-iec></obi-palette-day-night-iec>
              </obc-icon-button>`:null}
          ${this.showUserButton&&!this.inactive?s`<obc-icon-button
                class="user-button"
                variant="flat"
                part="user-button"
                @click=${this.userButtonClicked}
                ?activated=${this.userButtonActivated}
                ?disabled=${this.userButtonDisabled}
              >
                <obi-user></obi-user>
              </obc-icon-button>`:null}
          ${this.showAppsButton&&!this.inactive?s`<obc-icon-button
                class="apps-button"
                variant="flat"
                part="apps-button"
                @click=${this.appsButtonClicked}
                ?activated=${this.appsButtonActivated}
              >
                <obi-applications></obi-applications>
              </obc-icon-button>`:null}
          ${this.showClock?s`<slot name="clock"></slot>`:null}
          ${this.inactive?null:s`<obc-icon-button
                class="left-more-button"
                part="left-more-button"
                variant="flat"
                @click=${this.leftMoreButtonClicked}
                ?activated=${this.leftMoreButtonActivated}
              >
                <obi-more-vertical-google></obi-more-vertical-google>
              </obc-icon-button>`}
        </div>
      </nav>
    `}};k.styles=x(xo);_([n({type:String})],k.prototype,"appTitle",2);_([n({type:String})],k.prototype,"pageName",2);_([n({type:String})],k.prototype,"menuButtonIcon",2);_([n({type:Boolean})],k.prototype,"menuButtonActivated",2);_([n({type:Boolean})],k.prototype,"dimmingButtonActivated",2);_([n({type:Boolean})],k.prototype,"appsButtonActivated",2);_([n({type:Boolean})],k.prototype,"leftMoreButtonActivated",2);_([n({type:Boolean})],k.prototype,"userButtonActivated",2);_([n({type:Boolean})],k.prototype,"userButtonDisabled",2);_([n({type:Boolean})],k.prototype,"tall",2);_([n({type:Boolean})],k.prototype,"wideMenuButton",2);_([n({type:Boolean})],k.prototype,"showAppsButton",2);_([n({type:Boolean})],k.prototype,"showDimmingButton",2);_([n({type:Boolean})],k.prototype,"showUserButton",2);_([n({type:Boolean})],k.prototype,"showClock",2);_([n({type:Boolean})],k.prototype,"showDate",2);_([n({type:Boolean})],k.prototype,"showAppIcon",2);_([n({type:Boolean})],k.prototype,"inactive",2);_([n({type:Number})],k.prototype,"appButtonBreakpointPx",2);_([n({type:Number})],k.prototype,"dimmingButtonBreakpointPx",2);_([n({type:Number})],k.prototype,"appTitleBreakpointPx",2);_([n({type:Number})],k.prototype,"userButtonBreakpointPx",2);_([n({type:Number})],k.prototype,"appIconBreakpointPx",2);_([n({type:Boolean})],k.prototype,"settings",2);_([n({type:Array})],k.prototype,"breadcrumbItems",2);k=_([h("obc-top-bar")],k);var He=a=>a??g;var To=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

.wrapper {
  padding: 0;
  user-select: none;
  background: transparent;
  height: var(--ui-components-button-touch-target-size);
  min-width: var(--ui-components-button-touch-target-size);
  appearance: none;
  border: none;
  display: flex;
  align-items: center;
  justify-content: center;
  font-feature-settings:
    "liga" off,
    "clig" off;
  font-family: var(--font-family-main);
  font-size: var(--global-typography-ui-button-font-size);
  font-style: normal;
  font-weight: var(--global-typography-ui-button-font-weight);
  line-height: var(--global-typography-ui-button-line-height) /* 150% */;
  text-decoration: none;
}

.wrapper.full-width {
    width: 100%;
  }

.wrapper.full-width .visible-wrapper {
      width: 100%;
    }

.wrapper .visible-wrapper {
    border-radius: var(--ui-components-button-border-radius-top-left)
      var(--ui-components-button-border-radius-top-right)
      var(--ui-components-button-border-radius-bottom-right)
      var(--ui-components-button-border-radius-bottom-left);
    display: flex;
    align-items: center;
    justify-content: center;
    padding-left: calc(2 * var(--ui-components-button-padding-horizontal));
    padding-right: calc(2 * var(--ui-components-button-padding-horizontal));
    height: var(--ui-components-button-visual-size);
  }

.wrapper .icon {
    height: var(--ui-components-button-icon-size);
    width: var(--ui-components-button-icon-size);
  }

.wrapper:not(.hasIconLeading) .icon.leading {
    display: none;
    width: 0;
  }

.wrapper:not(.hasIconTrailing) .icon.trailing {
    display: none;
    width: 0;
  }

.wrapper .label {
    padding-left: var(--ui-components-button-label-spacing);
    padding-right: var(--ui-components-button-label-spacing);
  }

.wrapper.variant-normal {
            cursor: pointer;
}

.wrapper.variant-normal:focus {
            outline: none;
}

.wrapper.variant-normal .visible-wrapper {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

.wrapper.variant-normal.activated .visible-wrapper {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

.wrapper.variant-normal:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.variant-normal:active .visible-wrapper {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

.wrapper.variant-normal:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.variant-normal:disabled .visible-wrapper {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.wrapper.variant-normal.disabled .visible-wrapper {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.wrapper.variant-normal:disabled {
            cursor: not-allowed;
}

.wrapper.variant-normal.disabled {
            cursor: not-allowed;
}

.wrapper.variant-normal {
    color: var(--on-normal-active-color);
}

.wrapper.variant-normal .icon {
      color: var(--on-normal-neutral-color);
    }

.wrapper.variant-normal:disabled .icon {
      color: var(--on-normal-disabled-color);
    }

.wrapper.variant-flat {
            cursor: pointer;
}

.wrapper.variant-flat:focus {
            outline: none;
}

.wrapper.variant-flat .visible-wrapper {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.wrapper.variant-flat.activated .visible-wrapper {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

.wrapper.variant-flat:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.variant-flat:active .visible-wrapper {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

.wrapper.variant-flat:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.variant-flat:disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper.variant-flat.disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper.variant-flat:disabled {
            cursor: not-allowed;
}

.wrapper.variant-flat.disabled {
            cursor: not-allowed;
}

.wrapper.variant-flat {
    color: var(--on-flat-active-color);
}

.wrapper.variant-flat .icon {
      color: var(--on-flat-neutral-color);
    }

.wrapper.variant-flat:disabled .icon {
      color: var(--on-flat-disabled-color);
    }

.wrapper.variant-raised {
            cursor: pointer;
}

.wrapper.variant-raised:focus {
            outline: none;
}

.wrapper.variant-raised .visible-wrapper {
            border-color: var(--raised-enabled-border-color);
            background-color: var(--raised-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--raised-enabled-border-color);
            --base-background-color: var(--raised-enabled-background-color);
}

.wrapper.variant-raised.activated .visible-wrapper {
            border-color: var(--raised-activated-border-color);
            background-color: var(--raised-activated-background-color);
            --base-border-color: var(--raised-activated-border-color);
            --base-background-color: var(--raised-activated-background-color);
}

@media (hover:hover) {

.wrapper.variant-raised:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--raised-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--raised-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.variant-raised:active .visible-wrapper {
            border-color: var(--raised-pressed-border-color);
            background-color: var(--raised-pressed-background-color);
}

.wrapper.variant-raised:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.variant-raised:disabled .visible-wrapper {
            border-color: var(--raised-disabled-border-color);
            background-color: var(--raised-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-raised-disabled-color) !important;
}

.wrapper.variant-raised.disabled .visible-wrapper {
            border-color: var(--raised-disabled-border-color);
            background-color: var(--raised-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-raised-disabled-color) !important;
}

.wrapper.variant-raised:disabled {
            cursor: not-allowed;
}

.wrapper.variant-raised.disabled {
            cursor: not-allowed;
}

.wrapper.variant-raised {
    color: var(--on-raised-active-color);
}

.wrapper.variant-raised .icon {
      color: var(--on-raised-neutral-color);
    }

.wrapper.variant-raised:disabled .icon {
      color: var(--on-raised-disabled-color);
    }

.wrapper.segment-position-start {
    margin-right: -1px;
  }

.wrapper.segment-position-start .visible-wrapper {
      border-top-right-radius: 0;
      border-bottom-right-radius: 0;
    }

.wrapper.segment-position-middle .visible-wrapper {
    border-radius: 0;
  }

.wrapper.segment-position-end .visible-wrapper {
    border-top-left-radius: 0;
    border-bottom-left-radius: 0;
  }

:host:has(.segment-position-start),
:host:has(.segment-position-middle) {
  margin-right: -0.5px;
}

:host:has(.segment-position-middle),
:host:has(.segment-position-end) {
  margin-left: -0.5px;
}
`;var _a=Object.defineProperty,$a=Object.getOwnPropertyDescriptor,ie=(a,e,t,o)=>{for(var r=o>1?void 0:o?$a(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&_a(e,t,r),r};var G=class extends d{constructor(){super(...arguments),this.variant="normal",this.fullWidth=!1,this.disabled=!1,this.showLeadingIcon=!1,this.showTrailingIcon=!1,this.href=void 0,this.target=void 0,this.segmentPosition="single"}renderLeadingIcon(){return this.showLeadingIcon?T`
        <span class="icon leading" part="icon leading">
          <slot name="leading-icon"></slot>
        </span>
      `:T``}renderTrailingIcon(){return this.showTrailingIcon?T`
        <span class="icon trailing" part="icon trailing">
          <slot name="trailing-icon"></slot>
        </span>
      `:T``}render(){let a=this.href?Ce`a`:Ce`button`;return T`
      <${a}
        class=${$({wrapper:!0,["variant-"+this.variant]:!0,hasIconLeading:this.showLeadingIcon,hasIconTrailing:this.showTrailingIcon,"full-width":this.fullWidth,["segment-position-"+this.segmentPosition]:!0})}
        ?disabled=${this.disabled}
        href=${He(this.href)}
        target=${He(this.target)}
        part="wrapper"
      >
        <div class="visible-wrapper" part="visible-wrapper">
          ${this.renderLeadingIcon()}
          <span class="label" part="label">
            <slot></slot>
          </span>
          ${this.renderTrailingIcon()}
        </div>
      </${a}>
    `}};G.styles=x(To);ie([n({type:String})],G.prototype,"variant",2);ie([n({type:Boolean,reflect:!0})],G.prototype,"fullWidth",2);ie([n({type:Boolean})],G.prototype,"disabled",2);ie([n({type:Boolean})],G.prototype,"showLeadingIcon",2);ie([n({type:Boolean})],G.prototype,"showTrailingIcon",2);ie([n({type:String})],G.prototype,"href",2);ie([n({type:String})],G.prototype,"target",2);ie([n({type:String})],G.prototype,"segmentPosition",2);G=ie([h("obc-button")],G);var Io=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

* {
  box-sizing: border-box;
}

.wrapper {
  display: flex;
  flex-direction: row;
  min-width: var(--global-size-spacing-touch-target-min);
}

.wrapper:not(.type-flat) {
    padding: 0px var(--app-components-alert-button-padding-horizontal);
  }

.wrapper.large {
    height: var(--app-components-topbar-message-item-touch-target-size-tall);
    padding-top: var(--app-components-alert-button-tall-padding-vertical);
    padding-bottom: var(--app-components-alert-button-tall-padding-vertical);
  }

.wrapper.large .visible-wrapper,.wrapper.large .blink {
      height: 100%;
    }

.wrapper.type-flat {
    width: min-content;
  }

button {
  appearance: none;
  background: none;
  border: none;
  padding: 0;
  min-height: var(--global-size-spacing-touch-target-min);
  min-width: var(--global-size-spacing-touch-target-min);
  display: flex;
  align-items: center;
  flex-grow: 1;
  flex-basis: var(--global-size-spacing-touch-target-min);
}

.icon {
  display: block;
  width: var(--ui-components-icon-button-icon-size);
  height: var(--global-size-spacing-icon-icon-size-regular);
}

.alert-button {
  position: relative;
  display: flex;
  justify-content: center;
}

:is(.type-flat .alert-button) {
            cursor: pointer;
}

:is(.type-flat .alert-button):focus {
            outline: none;
}

:is(.type-flat .alert-button) .visible-wrapper {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.activated:is(.type-flat .alert-button) .visible-wrapper {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

:is(.type-flat .alert-button):hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-flat .alert-button):active .visible-wrapper {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

:is(.type-flat .alert-button):focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-flat .alert-button):disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.disabled:is(.type-flat .alert-button) .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

:is(.type-flat .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-flat .alert-button) {
            cursor: not-allowed;
}

:is(.type-flat .alert-button) {
            cursor: pointer;
}

:is(.type-flat .alert-button):focus {
            outline: none;
}

:is(.type-flat .alert-button) .blink {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.activated:is(.type-flat .alert-button) .blink {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

:is(.type-flat .alert-button):hover .blink {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-flat .alert-button):active .blink {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

:is(.type-flat .alert-button):focus-visible .blink {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-flat .alert-button):disabled .blink {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.disabled:is(.type-flat .alert-button) .blink {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

:is(.type-flat .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-flat .alert-button) {
            cursor: not-allowed;
}

.type-normal .alert-button .visible-wrapper,.type-enhanced .alert-button .visible-wrapper {
    width: 100%;
  }

:is(.type-normal .alert-button) {
            cursor: pointer;
}

:is(.type-normal .alert-button):focus {
            outline: none;
}

:is(.type-normal .alert-button) .visible-wrapper {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

.activated:is(.type-normal .alert-button) .visible-wrapper {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

:is(.type-normal .alert-button):hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-normal .alert-button):active .visible-wrapper {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

:is(.type-normal .alert-button):focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-normal .alert-button):disabled .visible-wrapper {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.disabled:is(.type-normal .alert-button) .visible-wrapper {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

:is(.type-normal .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-normal .alert-button) {
            cursor: not-allowed;
}

:is(.type-normal .alert-button) {
            cursor: pointer;
}

:is(.type-normal .alert-button):focus {
            outline: none;
}

:is(.type-normal .alert-button) .blink {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

.activated:is(.type-normal .alert-button) .blink {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

:is(.type-normal .alert-button):hover .blink {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-normal .alert-button):active .blink {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

:is(.type-normal .alert-button):focus-visible .blink {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-normal .alert-button):disabled .blink {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.disabled:is(.type-normal .alert-button) .blink {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

:is(.type-normal .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-normal .alert-button) {
            cursor: not-allowed;
}

:is(.type-enhanced.alert-type-alarm .alert-button) {
            cursor: pointer;
}

:is(.type-enhanced.alert-type-alarm .alert-button):focus {
            outline: none;
}

:is(.type-enhanced.alert-type-alarm .alert-button) .blink {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

.activated:is(.type-enhanced.alert-type-alarm .alert-button) .blink {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

:is(.type-enhanced.alert-type-alarm .alert-button):hover .blink {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-enhanced.alert-type-alarm .alert-button):active .blink {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

:is(.type-enhanced.alert-type-alarm .alert-button):focus-visible .blink {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-enhanced.alert-type-alarm .alert-button):disabled .blink {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.disabled:is(.type-enhanced.alert-type-alarm .alert-button) .blink {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

:is(.type-enhanced.alert-type-alarm .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-enhanced.alert-type-alarm .alert-button) {
            cursor: not-allowed;
}

:is(.type-enhanced.alert-type-alarm .alert-button) {
            cursor: pointer;
}

:is(.type-enhanced.alert-type-alarm .alert-button):focus {
            outline: none;
}

:is(.type-enhanced.alert-type-alarm .alert-button) .visible-wrapper {
            border-color: var(--alarm-enabled-border-color);
            background-color: var(--alarm-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--alarm-enabled-border-color);
            --base-background-color: var(--alarm-enabled-background-color);
}

.activated:is(.type-enhanced.alert-type-alarm .alert-button) .visible-wrapper {
            border-color: var(--alarm-activated-border-color);
            background-color: var(--alarm-activated-background-color);
            --base-border-color: var(--alarm-activated-border-color);
            --base-background-color: var(--alarm-activated-background-color);
}

@media (hover:hover) {

:is(.type-enhanced.alert-type-alarm .alert-button):hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--alarm-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--alarm-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-enhanced.alert-type-alarm .alert-button):active .visible-wrapper {
            border-color: var(--alarm-pressed-border-color);
            background-color: var(--alarm-pressed-background-color);
}

:is(.type-enhanced.alert-type-alarm .alert-button):focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-enhanced.alert-type-alarm .alert-button):disabled .visible-wrapper {
            border-color: var(--alarm-disabled-border-color);
            background-color: var(--alarm-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-alarm-disabled-color) !important;
}

.disabled:is(.type-enhanced.alert-type-alarm .alert-button) .visible-wrapper {
            border-color: var(--alarm-disabled-border-color);
            background-color: var(--alarm-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-alarm-disabled-color) !important;
}

:is(.type-enhanced.alert-type-alarm .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-enhanced.alert-type-alarm .alert-button) {
            cursor: not-allowed;
}

:is(.type-enhanced.alert-type-alarm .alert-button) .visible-wrapper {
      color: var(--on-alarm-active-color);
    }

:is(.type-enhanced.alert-type-warning .alert-button) {
            cursor: pointer;
}

:is(.type-enhanced.alert-type-warning .alert-button):focus {
            outline: none;
}

:is(.type-enhanced.alert-type-warning .alert-button) .blink {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

.activated:is(.type-enhanced.alert-type-warning .alert-button) .blink {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

:is(.type-enhanced.alert-type-warning .alert-button):hover .blink {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-enhanced.alert-type-warning .alert-button):active .blink {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

:is(.type-enhanced.alert-type-warning .alert-button):focus-visible .blink {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-enhanced.alert-type-warning .alert-button):disabled .blink {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.disabled:is(.type-enhanced.alert-type-warning .alert-button) .blink {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

:is(.type-enhanced.alert-type-warning .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-enhanced.alert-type-warning .alert-button) {
            cursor: not-allowed;
}

:is(.type-enhanced.alert-type-warning .alert-button) {
            cursor: pointer;
}

:is(.type-enhanced.alert-type-warning .alert-button):focus {
            outline: none;
}

:is(.type-enhanced.alert-type-warning .alert-button) .visible-wrapper {
            border-color: var(--warning-enabled-border-color);
            background-color: var(--warning-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--warning-enabled-border-color);
            --base-background-color: var(--warning-enabled-background-color);
}

.activated:is(.type-enhanced.alert-type-warning .alert-button) .visible-wrapper {
            border-color: var(--warning-activated-border-color);
            background-color: var(--warning-activated-background-color);
            --base-border-color: var(--warning-activated-border-color);
            --base-background-color: var(--warning-activated-background-color);
}

@media (hover:hover) {

:is(.type-enhanced.alert-type-warning .alert-button):hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--warning-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--warning-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-enhanced.alert-type-warning .alert-button):active .visible-wrapper {
            border-color: var(--warning-pressed-border-color);
            background-color: var(--warning-pressed-background-color);
}

:is(.type-enhanced.alert-type-warning .alert-button):focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-enhanced.alert-type-warning .alert-button):disabled .visible-wrapper {
            border-color: var(--warning-disabled-border-color);
            background-color: var(--warning-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-warning-disabled-color) !important;
}

.disabled:is(.type-enhanced.alert-type-warning .alert-button) .visible-wrapper {
            border-color: var(--warning-disabled-border-color);
            background-color: var(--warning-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-warning-disabled-color) !important;
}

:is(.type-enhanced.alert-type-warning .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-enhanced.alert-type-warning .alert-button) {
            cursor: not-allowed;
}

:is(.type-enhanced.alert-type-warning .alert-button) .visible-wrapper {
      color: var(--on-warning-active-color);
    }

:is(.type-enhanced.alert-type-caution .alert-button) {
            cursor: pointer;
}

:is(.type-enhanced.alert-type-caution .alert-button):focus {
            outline: none;
}

:is(.type-enhanced.alert-type-caution .alert-button) .blink {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

.activated:is(.type-enhanced.alert-type-caution .alert-button) .blink {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

:is(.type-enhanced.alert-type-caution .alert-button):hover .blink {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-enhanced.alert-type-caution .alert-button):active .blink {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

:is(.type-enhanced.alert-type-caution .alert-button):focus-visible .blink {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-enhanced.alert-type-caution .alert-button):disabled .blink {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.disabled:is(.type-enhanced.alert-type-caution .alert-button) .blink {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

:is(.type-enhanced.alert-type-caution .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-enhanced.alert-type-caution .alert-button) {
            cursor: not-allowed;
}

:is(.type-enhanced.alert-type-caution .alert-button) {
            cursor: pointer;
}

:is(.type-enhanced.alert-type-caution .alert-button):focus {
            outline: none;
}

:is(.type-enhanced.alert-type-caution .alert-button) .visible-wrapper {
            border-color: var(--caution-enabled-border-color);
            background-color: var(--caution-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--caution-enabled-border-color);
            --base-background-color: var(--caution-enabled-background-color);
}

.activated:is(.type-enhanced.alert-type-caution .alert-button) .visible-wrapper {
            border-color: var(--caution-activated-border-color);
            background-color: var(--caution-activated-background-color);
            --base-border-color: var(--caution-activated-border-color);
            --base-background-color: var(--caution-activated-background-color);
}

@media (hover:hover) {

:is(.type-enhanced.alert-type-caution .alert-button):hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--caution-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--caution-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.type-enhanced.alert-type-caution .alert-button):active .visible-wrapper {
            border-color: var(--caution-pressed-border-color);
            background-color: var(--caution-pressed-background-color);
}

:is(.type-enhanced.alert-type-caution .alert-button):focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.type-enhanced.alert-type-caution .alert-button):disabled .visible-wrapper {
            border-color: var(--caution-disabled-border-color);
            background-color: var(--caution-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-caution-disabled-color) !important;
}

.disabled:is(.type-enhanced.alert-type-caution .alert-button) .visible-wrapper {
            border-color: var(--caution-disabled-border-color);
            background-color: var(--caution-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-caution-disabled-color) !important;
}

:is(.type-enhanced.alert-type-caution .alert-button):disabled {
            cursor: not-allowed;
}

.disabled:is(.type-enhanced.alert-type-caution .alert-button) {
            cursor: not-allowed;
}

:is(.type-enhanced.alert-type-caution .alert-button) .visible-wrapper {
      color: var(--on-caution-active-color);
    }

.alert-button .visible-wrapper,.alert-button .blink {
    border-radius: var(--ui-components-button-border-radius-top-left)
      var(--ui-components-button-border-radius-top-right)
      var(--ui-components-button-border-radius-bottom-right)
      var(--ui-components-button-border-radius-bottom-left);
    height: var(--ui-components-icon-button-visual-target-size);
    min-width: var(--ui-components-icon-button-visual-target-size);
    display: flex;
    justify-content: center;
    align-items: center;
    color: var(--on-normal-neutral-color);
    font-family: var(--font-family-main);
    font-weight: var(--global-typography-ui-button-font-weight);
    font-size: var(--global-typography-ui-button-font-size);
    line-height: var(--global-typography-ui-button-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
  }

.has-silence :is(.alert-button .visible-wrapper,.alert-button .blink) {
      border-top-right-radius: 0;
      border-bottom-right-radius: 0;
    }

.type-flat .alert-button .visible-wrapper {
    color: var(--on-flat-neutral-color);
  }

.alert-button .blink {
    position: absolute;
    top: 0;
    right: 0;
    bottom: 0;
    left: 0;
    margin: auto;
  }

.type-flat :is(.alert-button .blink) {
      width: min-content;
    }

:is(.blinking.alert-type-alarm .alert-button) .visible-wrapper {
    opacity: var(--alarm-blink-on);
  }

:is(.blinking.alert-type-alarm .alert-button) .blink {
    opacity: var(--alarm-blink-off);
  }

:is(.blinking.alert-type-warning .alert-button) .visible-wrapper {
    opacity: var(--warning-blink-on);
  }

:is(.blinking.alert-type-warning .alert-button) .blink {
    opacity: var(--warning-blink-off);
  }

.counter .alert-button .visible-wrapper,
.counter .alert-button .blink {
  padding: 0px var(--ui-components-button-padding-horizontal);
  gap: var(--app-components-global-alert-item-counter-spacing);
}

.alert-type-alarm {
  --icon-fill: var(--alarm-enabled-background-color);
  --icon-stroke: var(--alarm-pressed-border-color);
}

.alert-type-warning {
  --icon-fill: var(--warning-enabled-background-color);
  --icon-stroke: var(--warning-pressed-border-color);
}

.alert-type-caution {
  --icon-fill: var(--caution-enabled-background-color);
  --icon-stroke: var(--caution-pressed-border-color);
}

.silence-button {
            cursor: pointer;
}

.silence-button:focus {
            outline: none;
}

.silence-button .visible-wrapper {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

.silence-button.activated .visible-wrapper {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

.silence-button:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.silence-button:active .visible-wrapper {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

.silence-button:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.silence-button:disabled .visible-wrapper {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.silence-button.disabled .visible-wrapper {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.silence-button:disabled {
            cursor: not-allowed;
}

.silence-button.disabled {
            cursor: not-allowed;
}

.silence-button {
  color: var(--on-normal-neutral-color);
}

.silence-button .visible-wrapper {
    width: 100%;
    height: var(--ui-components-icon-button-visual-target-size);
    border-radius: 0 var(--ui-components-button-border-radius-top-right)
      var(--ui-components-button-border-radius-bottom-right) 0;
    border-left: 0;
    display: flex;
    justify-content: center;
    align-items: center;
  }
`;var Ea=Object.defineProperty,Sa=Object.getOwnPropertyDescriptor,jo=(a,e,t,o)=>{for(var r=o>1?void 0:o?Sa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Ea(e,t,r),r},tr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22ZM8 17H16V10C16 8.9 15.6083 7.95833 14.825 7.175C14.0417 6.39167 13.1 6 12 6C10.9 6 9.95833 6.39167 9.175 7.175C8.39167 7.95833 8 8.9 8 10V17Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22ZM8 17H16V10C16 8.9 15.6083 7.95833 14.825 7.175C14.0417 6.39167 13.1 6 12 6C10.9 6 9.95833 6.39167 9.175 7.175C8.39167 7.95833 8 8.9 8 10V17Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};tr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;jo([n({type:Boolean})],tr.prototype,"useCssColor",2);tr=jo([h("obi-alerts")],tr);var Ba=Object.defineProperty,Ma=Object.getOwnPropertyDescriptor,Uo=(a,e,t,o)=>{for(var r=o>1?void 0:o?Ma(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Ba(e,t,r),r},ar=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};ar.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Uo([n({type:Boolean})],ar.prototype,"useCssColor",2);ar=Uo([h("obi-alerts-active")],ar);var Oa=Object.defineProperty,za=Object.getOwnPropertyDescriptor,No=(a,e,t,o)=>{for(var r=o>1?void 0:o?za(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Oa(e,t,r),r},ir=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M14.1716 17H20V5H4V17H9.82843L12 19.1716L14.1716 17ZM12 22L9 19H5.2C4.0799 19 3.51984 19 3.09202 18.782C2.71569 18.5903 2.40973 18.2843 2.21799 17.908C2 17.4802 2 16.9201 2 15.8V6.2C2 5.0799 2 4.51984 2.21799 4.09202C2.40973 3.71569 2.71569 3.40973 3.09202 3.21799C3.51984 3 4.07989 3 5.2 3H18.8C19.9201 3 20.4802 3 20.908 3.21799C21.2843 3.40973 21.5903 3.71569 21.782 4.09202C22 4.51984 22 5.08008 22 6.20055V15.7994C22 16.9199 22 17.4802 21.782 17.908C21.5903 18.2843 21.2843 18.5903 20.908 18.782C20.4802 19 19.9201 19 18.8 19H15L12 22Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M14.1716 17H20V5H4V17H9.82843L12 19.1716L14.1716 17ZM12 22L9 19H5.2C4.0799 19 3.51984 19 3.09202 18.782C2.71569 18.5903 2.40973 18.2843 2.21799 17.908C2 17.4802 2 16.9201 2 15.8V6.2C2 5.0799 2 4.51984 2.21799 4.09202C2.40973 3.71569 2.71569 3.40973 3.09202 3.21799C3.51984 3 4.07989 3 5.2 3H18.8C19.9201 3 20.4802 3 20.908 3.21799C21.2843 3.40973 21.5903 3.71569 21.782 4.09202C22 4.51984 22 5.08008 22 6.20055V15.7994C22 16.9199 22 17.4802 21.782 17.908C21.5903 18.2843 21.2843 18.5903 20.908 18.782C20.4802 19 19.9201 19 18.8 19H15L12 22Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};ir.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;No([n({type:Boolean})],ir.prototype,"useCssColor",2);ir=No([h("obi-notification")],ir);var Va=Object.defineProperty,Ha=Object.getOwnPropertyDescriptor,Ro=(a,e,t,o)=>{for(var r=o>1?void 0:o?Ha(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Va(e,t,r),r},lr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M5 4C3.89543 4 3 4.89543 3 6V16C3 17.1046 3.89543 18 5 18H9L12 21L15 18H19C20.1046 18 21 17.1046 21 16V6C21 4.89543 20.1046 4 19 4H5Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M5 4C3.89543 4 3 4.89543 3 6V16C3 17.1046 3.89543 18 5 18H9L12 21L15 18H19C20.1046 18 21 17.1046 21 16V6C21 4.89543 20.1046 4 19 4H5Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};lr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Ro([n({type:Boolean})],lr.prototype,"useCssColor",2);lr=Ro([h("obi-notification-filled")],lr);var Aa=Object.defineProperty,Pa=Object.getOwnPropertyDescriptor,Fo=(a,e,t,o)=>{for(var r=o>1?void 0:o?Pa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Aa(e,t,r),r},nr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M9 19L12 22L15 19H20C21.1046 19 22 18.1046 22 17V5C22 3.89543 21.1046 3 20 3H4C2.89543 3 2 3.89543 2 5V17C2 18.1046 2.89543 19 4 19H9ZM12 19.1716L14.1716 17H20V5H4L4 17H9.82843L12 19.1716Z" fill="currentColor"/>
<path d="M9.73374 14.6603L11.9999 13.3297L14.2661 14.6603C14.5878 14.8492 14.9786 14.5593 14.8912 14.1967L14.2965 11.7277L16.279 10.0676C16.5695 9.82438 16.4181 9.35125 16.0403 9.32191L13.4152 9.11796L12.3877 6.75425C12.2403 6.41525 11.7595 6.41525 11.6122 6.75425L10.5846 9.11796L7.95951 9.32191C7.58176 9.35125 7.43032 9.82438 7.72082 10.0676L9.70335 11.7277L9.10859 14.1967C9.02124 14.5593 9.41208 14.8492 9.73374 14.6603Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M9 19L12 22L15 19H20C21.1046 19 22 18.1046 22 17V5C22 3.89543 21.1046 3 20 3H4C2.89543 3 2 3.89543 2 5V17C2 18.1046 2.89543 19 4 19H9ZM12 19.1716L14.1716 17H20V5H4L4 17H9.82843L12 19.1716Z" style="fill: var(--element-active-color)"/>
<path d="M9.73374 14.6603L11.9999 13.3297L14.2661 14.6603C14.5878 14.8492 14.9786 14.5593 14.8912 14.1967L14.2965 11.7277L16.279 10.0676C16.5695 9.82438 16.4181 9.35125 16.0403 9.32191L13.4152 9.11796L12.3877 6.75425C12.2403 6.41525 11.7595 6.41525 11.6122 6.75425L10.5846 9.11796L7.95951 9.32191C7.58176 9.35125 7.43032 9.82438 7.72082 10.0676L9.70335 11.7277L9.10859 14.1967C9.02124 14.5593 9.41208 14.8492 9.73374 14.6603Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};nr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Fo([n({type:Boolean})],nr.prototype,"useCssColor",2);nr=Fo([h("obi-notification-advice")],nr);var Za=Object.defineProperty,Da=Object.getOwnPropertyDescriptor,Wo=(a,e,t,o)=>{for(var r=o>1?void 0:o?Da(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Za(e,t,r),r},sr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M4 19C2.89543 19 2 18.1046 2 17V5C2 3.89543 2.89543 3 4 3H20C21.1046 3 22 3.89543 22 5V17C22 18.1046 21.1046 19 20 19H15L12 22L9 19H4ZM11.9999 13.5759L9.32009 15.1495C8.93971 15.3728 8.47753 15.03 8.58083 14.6012L9.28416 11.6815L6.93972 9.7184C6.5962 9.43075 6.77528 8.87125 7.22199 8.83654L10.3263 8.59537L11.5414 5.80017C11.7157 5.39929 12.2842 5.39929 12.4585 5.80017L13.6736 8.59537L16.7779 8.83654C17.2246 8.87125 17.4037 9.43075 17.0602 9.7184L14.7157 11.6815L15.4191 14.6012C15.5224 15.03 15.0602 15.3728 14.6798 15.1495L11.9999 13.5759Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M4 19C2.89543 19 2 18.1046 2 17V5C2 3.89543 2.89543 3 4 3H20C21.1046 3 22 3.89543 22 5V17C22 18.1046 21.1046 19 20 19H15L12 22L9 19H4ZM11.9999 13.5759L9.32009 15.1495C8.93971 15.3728 8.47753 15.03 8.58083 14.6012L9.28416 11.6815L6.93972 9.7184C6.5962 9.43075 6.77528 8.87125 7.22199 8.83654L10.3263 8.59537L11.5414 5.80017C11.7157 5.39929 12.2842 5.39929 12.4585 5.80017L13.6736 8.59537L16.7779 8.83654C17.2246 8.87125 17.4037 9.43075 17.0602 9.7184L14.7157 11.6815L15.4191 14.6012C15.5224 15.03 15.0602 15.3728 14.6798 15.1495L11.9999 13.5759Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};sr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Wo([n({type:Boolean})],sr.prototype,"useCssColor",2);sr=Wo([h("obi-notification-advice-active")],sr);var Ta=Object.defineProperty,Ia=Object.getOwnPropertyDescriptor,qo=(a,e,t,o)=>{for(var r=o>1?void 0:o?Ia(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Ta(e,t,r),r},cr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M4.51477 2.10051L3.10056 3.51473L7.58576 7.99993H4.6C4.03995 7.99993 3.75992 7.99993 3.54601 8.10892C3.35785 8.20479 3.20487 8.35777 3.10899 8.54594C3 8.75985 3 9.03987 3 9.59993V14.3999C3 14.96 3 15.24 3.10899 15.4539C3.20487 15.6421 3.35785 15.7951 3.54601 15.8909C3.75992 15.9999 4.03995 15.9999 4.6 15.9999H11L16.6343 21.6342C17.0627 22.0626 17.2769 22.2768 17.4608 22.2913C17.6203 22.3038 17.7763 22.2393 17.8802 22.1175C18 21.9773 18 21.6744 18 21.0686V18.4142L20.4853 20.8995L21.8995 19.4853L4.51477 2.10051ZM5 9.99993H9.58576L16 16.4142V18.1715L11.8284 13.9999H5V9.99993Z" fill="currentColor"/>
<path d="M12.1213 6.8786L13.5355 8.29282L16 5.82835V10.7573L18 12.7573V2.9313C18 2.32548 18 2.02257 17.8802 1.88231C17.7763 1.76061 17.6203 1.69602 17.4608 1.70858C17.2769 1.72305 17.0627 1.93724 16.6343 2.36561L12.1213 6.8786Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M4.51477 2.10051L3.10056 3.51473L7.58576 7.99993H4.6C4.03995 7.99993 3.75992 7.99993 3.54601 8.10892C3.35785 8.20479 3.20487 8.35777 3.10899 8.54594C3 8.75985 3 9.03987 3 9.59993V14.3999C3 14.96 3 15.24 3.10899 15.4539C3.20487 15.6421 3.35785 15.7951 3.54601 15.8909C3.75992 15.9999 4.03995 15.9999 4.6 15.9999H11L16.6343 21.6342C17.0627 22.0626 17.2769 22.2768 17.4608 22.2913C17.6203 22.3038 17.7763 22.2393 17.8802 22.1175C18 21.9773 18 21.6744 18 21.0686V18.4142L20.4853 20.8995L21.8995 19.4853L4.51477 2.10051ZM5 9.99993H9.58576L16 16.4142V18.1715L11.8284 13.9999H5V9.99993Z" style="fill: var(--element-active-color)"/>
<path d="M12.1213 6.8786L13.5355 8.29282L16 5.82835V10.7573L18 12.7573V2.9313C18 2.32548 18 2.02257 17.8802 1.88231C17.7763 1.76061 17.6203 1.69602 17.4608 1.70858C17.2769 1.72305 17.0627 1.93724 16.6343 2.36561L12.1213 6.8786Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};cr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;qo([n({type:Boolean})],cr.prototype,"useCssColor",2);cr=qo([h("obi-silence-iec")],cr);var ja=Object.defineProperty,Ua=Object.getOwnPropertyDescriptor,Go=(a,e,t,o)=>{for(var r=o>1?void 0:o?Ua(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ja(e,t,r),r},dr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22Z" fill="currentColor"/>
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22ZM8 17H16V10C16 8.9 15.6083 7.95833 14.825 7.175C14.0417 6.39167 13.1 6 12 6C10.9 6 9.95833 6.39167 9.175 7.175C8.39167 7.95833 8 8.9 8 10V17Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22Z" style="fill: var(--alert-alarm-color)"/>
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22ZM8 17H16V10C16 8.9 15.6083 7.95833 14.825 7.175C14.0417 6.39167 13.1 6 12 6C10.9 6 9.95833 6.39167 9.175 7.175C8.39167 7.95833 8 8.9 8 10V17Z" style="fill: var(--alert-alarm-outline-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};dr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Go([n({type:Boolean})],dr.prototype,"useCssColor",2);dr=Go([h("obi-alerts-alarm-twotone")],dr);var Na=Object.defineProperty,Ra=Object.getOwnPropertyDescriptor,Ko=(a,e,t,o)=>{for(var r=o>1?void 0:o?Ra(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Na(e,t,r),r},pr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22Z" fill="currentColor"/>
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22ZM8 17H16V10C16 8.9 15.6083 7.95833 14.825 7.175C14.0417 6.39167 13.1 6 12 6C10.9 6 9.95833 6.39167 9.175 7.175C8.39167 7.95833 8 8.9 8 10V17Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22Z" style="fill: var(--warning-enabled-background-color)"/>
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22ZM8 17H16V10C16 8.9 15.6083 7.95833 14.825 7.175C14.0417 6.39167 13.1 6 12 6C10.9 6 9.95833 6.39167 9.175 7.175C8.39167 7.95833 8 8.9 8 10V17Z" style="fill: var(--alert-warning-outline-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};pr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Ko([n({type:Boolean})],pr.prototype,"useCssColor",2);pr=Ko([h("obi-alerts-warning-twotone")],pr);var Fa=Object.defineProperty,Wa=Object.getOwnPropertyDescriptor,Yo=(a,e,t,o)=>{for(var r=o>1?void 0:o?Wa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Fa(e,t,r),r},hr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22Z" fill="currentColor"/>
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22ZM8 17H16V10C16 8.9 15.6083 7.95833 14.825 7.175C14.0417 6.39167 13.1 6 12 6C10.9 6 9.95833 6.39167 9.175 7.175C8.39167 7.95833 8 8.9 8 10V17Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22Z" style="fill: var(--alert-caution-color)"/>
<path d="M4 19V17H6V10C6 8.61667 6.41667 7.3875 7.25 6.3125C8.08333 5.2375 9.16667 4.53333 10.5 4.2V3.5C10.5 3.08333 10.6458 2.72917 10.9375 2.4375C11.2292 2.14583 11.5833 2 12 2C12.4167 2 12.7708 2.14583 13.0625 2.4375C13.3542 2.72917 13.5 3.08333 13.5 3.5V4.2C14.8333 4.53333 15.9167 5.2375 16.75 6.3125C17.5833 7.3875 18 8.61667 18 10V17H20V19H4ZM12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H14C14 20.55 13.8042 21.0208 13.4125 21.4125C13.0208 21.8042 12.55 22 12 22ZM8 17H16V10C16 8.9 15.6083 7.95833 14.825 7.175C14.0417 6.39167 13.1 6 12 6C10.9 6 9.95833 6.39167 9.175 7.175C8.39167 7.95833 8 8.9 8 10V17Z" style="fill: var(--alert-caution-outline-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};hr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;Yo([n({type:Boolean})],hr.prototype,"useCssColor",2);hr=Yo([h("obi-alerts-caution-twotone")],hr);var A=(a=>(a.Alarm="alarm",a.Warning="warning",a.Caution="caution",a))(A||{});var qa=Object.defineProperty,Ga=Object.getOwnPropertyDescriptor,R=(a,e,t,o)=>{for(var r=o>1?void 0:o?Ga(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&qa(e,t,r),r};var I=class extends d{constructor(){super(...arguments),this.nAlerts=0,this.type="normal",this.large=!1,this.showSilenceButton=!1,this.silenceButtonDisabled=!1,this.counter=!1,this.blinking=!1,this.flatMaxBreakpointPx=0,this.silenceButtonMinBreakpointPx=0,this.width=window.innerWidth,this.resizeListener=()=>{this.width=window.innerWidth}}connectedCallback(){super.connectedCallback(),window.addEventListener("resize",this.resizeListener)}disconnectedCallback(){window.removeEventListener("resize",this.resizeListener),super.disconnectedCallback()}alertIcon(){return this.nAlerts===0?s`<obi-alerts class="icon"></obi-alerts>`:this.type==="enhanced"?s`<obi-alerts-active class="icon"></obi-alerts-active>`:this.alertType===A.Alarm?s`<obi-alerts-alarm-twotone
          useCssColor
          class="icon"
        ></obi-alerts-alarm-twotone>`:this.alertType===A.Warning?s`<obi-alerts-warning-twotone
          useCssColor
          class="icon"
        ></obi-alerts-warning-twotone>`:s`<obi-alerts-caution-twotone
          useCssColor
          class="icon"
        ></obi-alerts-caution-twotone>`}alertIconNegative(){return this.nAlerts===0||this.type!=="enhanced"?s`<obi-alerts class="icon"></obi-alerts>`:this.alertType===A.Alarm?s`<obi-alerts-alarm-twotone
        useCssColor
        class="icon"
      ></obi-alerts-alarm-twotone>`:this.alertType===A.Warning?s`<obi-alerts-warning-twotone
        useCssColor
        class="icon"
      ></obi-alerts-warning-twotone>`:s`<obi-alerts-caution-twotone
        useCssColor
        class="icon"
      ></obi-alerts-caution-twotone>`}get activeType(){return this.type==="flat"||this.width<this.flatMaxBreakpointPx?"flat":this.type}get showSilenceButtonDynamic(){return this.showSilenceButton&&this.width>=this.silenceButtonMinBreakpointPx&&this.activeType!=="flat"}render(){let a=this.nAlerts>0,e=this.counter&&a&&this.activeType!=="flat",t=this.blinking&&a&&this.alertType!==A.Caution;return s`
      <div
        class=${$({wrapper:!0,[`alert-type-${this.alertType??"none"}`]:!0,counter:e,"has-silence":this.showSilenceButtonDynamic,[`type-${this.activeType}`]:!0,blinking:t,large:this.large})}
      >
        <button
          class="alert-button"
          @click=${()=>this.dispatchEvent(new CustomEvent("click-alert"))}
        >
          ${t?s` <div class="blink">
                ${this.alertIconNegative()}
                ${e?s`<div class="badge">${this.nAlerts}</div>`:null}
              </div>`:g}
          <div class="visible-wrapper">
            ${this.alertIcon()}
            ${e?s`<div class="badge">${this.nAlerts}</div>`:g}
          </div>
        </button>

        ${this.showSilenceButtonDynamic?s`
              <button
                class="silence-button"
                @click=${()=>this.dispatchEvent(new CustomEvent("click-silence"))}
                ?disabled=${this.silenceButtonDisabled}
              >
                <div class="visible-wrapper">
                  <obi-silence-iec class="icon"></obi-silence-iec>
                </div>
              </button>
            `:null}
      </div>
    `}};I.styles=x(Io);R([n({type:Number})],I.prototype,"nAlerts",2);R([n({type:String})],I.prototype,"alertType",2);R([n({type:String})],I.prototype,"type",2);R([n({type:Boolean})],I.prototype,"large",2);R([n({type:Boolean})],I.prototype,"showSilenceButton",2);R([n({type:Boolean})],I.prototype,"silenceButtonDisabled",2);R([n({type:Boolean})],I.prototype,"counter",2);R([n({type:Boolean})],I.prototype,"blinking",2);R([n({type:Number})],I.prototype,"flatMaxBreakpointPx",2);R([n({type:Number})],I.prototype,"silenceButtonMinBreakpointPx",2);R([Fe()],I.prototype,"width",2);I=R([h("obc-alert-button")],I);var Jo=(a,e,t)=>{for(let o of e)if(o[0]===a)return(0,o[1])();return t?.()};var Xo=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

:host {
  --action-width: 82px;
  --trailing-icon-size: var(
    --app-components-alert-components-general-notification-item-icon-size-large,
    32px
  );
  display: block;
}

obc-message-menu-item::part(trailing-icon) {
  width: var(--trailing-icon-size);
  height: var(--trailing-icon-size);
  flex-shrink: 0;
}

[slot="trailing-icon"] {
  width: var(--trailing-icon-size);
  height: var(--trailing-icon-size);
}
`;var Qo=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

* {
  box-sizing: border-box;
  user-select: none;
}

.action-button-container {
  flex-shrink: 0;
  display: flex;
  align-items: center;
  justify-content: center;
  gap: var(--app-components-message-menu-item-label-spacing);
  min-width: var(--action-width, 0);
  height: var(--ui-components-button-touch-target-size);
}

.wrapper {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.wrapper:focus {
            outline: none;
}

.wrapper.activated {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

.wrapper:hover {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper:active {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

.wrapper:focus-visible {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper:disabled {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper.disabled {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper {
  width: 100%;
  display: flex;
  container-type: inline-size;
  min-height: var(--app-components-notification-menu-item-touch-target);
  align-items: flex-start;
  padding: var(--app-components-message-menu-item-padding-vertical-4)
    var(--app-components-message-menu-item-padding-horizontal)
    var(--app-components-message-menu-item-padding-vertical-4)
    var(--app-components-message-menu-item-padding-horizontal);
  appearance: none;
  gap: var(--app-components-message-menu-item-label-spacing);
  border: none;
  border-bottom: 1px solid var(--border-divider-color);
}

.wrapper .content-container {
    display: flex;
    flex-grow: 1;
    min-width: 0;
    gap: var(--app-components-message-menu-item-label-spacing);
    padding: var(--app-components-message-menu-item-padding-vertical-12) 0px;
    align-items: center;
  }

.wrapper .text-container {
    flex-grow: 1;
    min-width: 0;
    display: grid;
    column-gap: var(--app-components-message-menu-item-label-spacing);
    grid-template-areas: "title description date chevron";
    grid-template-columns:
      minmax(0, min-content) minmax(0, 1fr)
      min-content min-content;
    text-align: left;
  }

.wrapper .title-container {
    grid-area: title;
    font-family: var(--font-family-main);
    font-weight: var(--font-weight-bold);
    font-size: var(--global-typography-ui-body-active-font-size);
    line-height: var(--global-typography-ui-body-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--on-flat-active-color);
    white-space: nowrap;
  }

.wrapper .description-container {
    grid-area: description;
    font-family: var(--font-family-main);
    font-weight: var(--global-typography-ui-body-font-weight);
    font-size: var(--global-typography-ui-body-font-size);
    line-height: var(--global-typography-ui-body-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--element-neutral-color);
  }

:is(.wrapper.active-size-single-line,.wrapper.active-size-double-line) .description-container {
      min-width: 0;
      overflow: hidden;
      text-overflow: ellipsis;
      white-space: nowrap;
    }

:is(.wrapper.active-size-single-line,.wrapper.active-size-double-line) .title-container {
      overflow: hidden;
      text-overflow: ellipsis;
      white-space: nowrap;
    }

.wrapper .date-container {
    grid-area: date;
    font-family: var(--font-family-main);
    font-weight: var(--font-weight-regular);
    font-size: var(--global-typography-ui-label-font-size);
    line-height: var(--global-typography-ui-label-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    display: flex;
    align-items: center;
    justify-content: flex-end;
    gap: var(--app-components-message-menu-item-label-spacing);

    color: var(--element-neutral-color);
  }

:is(.wrapper .date-container) .day,:is(.wrapper .date-container) .time {
      font-family: var(--font-family-main);
      font-weight: var(--font-weight-regular);
      font-size: var(--global-typography-ui-label-font-size);
      line-height: var(--global-typography-ui-label-line-height);
      font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    }

.wrapper .chevron {
    grid-area: chevron;
    width: var(--app-components-message-menu-item-icon-size-regular);
    height: var(--app-components-message-menu-item-icon-size-regular);
    color: var(--on-flat-neutral-color);
  }

.wrapper .icon-container {
    display: flex;

    gap: var(--app-components-message-menu-item-label-spacing);
  }

.wrapper.enhanced-icon .icon-container {
    padding: var(
        --app-components-message-menu-item-icon-container-padding-vertical
      )
      0px;
  }

.wrapper .icon {
    width: var(--app-components-message-menu-item-icon-size-regular);
    height: var(--app-components-message-menu-item-icon-size-regular);
    color: var(--on-flat-neutral-color);
  }

.wrapper.enhanced-icon .icon {
    width: var(--app-components-message-menu-item-icon-size-large);
    height: var(--app-components-message-menu-item-icon-size-large);
  }

.wrapper.active-size-double-line .text-container {
      grid-template-areas: "title date chevron" "description description description";
      grid-template-columns: 1fr min-content min-content;
    }

.wrapper.active-size-double-line .icon-container {
      align-self: flex-start;
    }

.wrapper.active-size-multi-line .text-container {
      grid-template-areas: "title date chevron" "description description description";
      grid-template-columns: 1fr min-content min-content;
    }

.wrapper.active-size-multi-line .icon-container {
      align-self: flex-start;
    }

.wrapper.size-multi-line .text-container {
      grid-template-areas: "title date" "description description";
    }

.trailing-icon {
  width: var(
    --app-components-alert-components-general-notification-item-icon-size-large
  );
  height: var(
    --app-components-alert-components-general-notification-item-icon-size-large
  );
  display: flex;
  align-items: center;
  justify-content: center;
  color: var(--on-flat-neutral-color);
}

/* Vertical stack direction */

.wrapper.stack-vertical {
  flex-direction: column;
  align-items: stretch;
  padding: var(--app-components-message-menu-item-padding-vertical-8)
    var(--app-components-message-menu-item-padding-horizontal)
    var(--app-components-message-menu-item-padding-vertical-8)
    var(--app-components-message-menu-item-padding-horizontal);
}

.wrapper.stack-vertical .content-container {
    width: 100%;
  }

.wrapper.stack-vertical .action-button-container {
    width: 100%;
    height: auto;
  }

:is(.wrapper.stack-vertical .action-button-container) obc-button {
      flex: 1;
    }

/* Vertical stack with enhanced icons */

.wrapper.stack-vertical.enhanced-icon {
  padding: var(--app-components-message-menu-item-padding-vertical-4)
    var(--app-components-message-menu-item-padding-horizontal)
    var(--app-components-message-menu-item-padding-vertical-8)
    var(--app-components-message-menu-item-padding-horizontal);
}

:host:has(.action-button-container:hover) .wrapper {
  background-color: var(--flat-hover-background-color);
}

/* Enhanced icon horizontal (default) */

.enhanced-icon.wrapper:not(.stack-vertical) {
  padding: var(--app-components-message-menu-item-padding-vertical-8)
    var(--app-components-message-menu-item-padding-horizontal)
    var(--app-components-message-menu-item-padding-vertical-8)
    var(--app-components-message-menu-item-padding-horizontal);
}

.enhanced-icon.wrapper:not(.stack-vertical) .content-container {
    padding: var(--app-components-message-menu-item-padding-vertical-4) 0px;
  }

:is(.enhanced-icon.wrapper.active-size-double-line:not(.stack-vertical),.enhanced-icon.wrapper.active-size-multi-line:not(.stack-vertical)) .text-container {
      padding: 8px 0px;
    }

@keyframes enter {
  0% {
    clip-path: polygon(0 100%, 100% 100%, 100% 100%, 0 100%);
    transform: translateY(-100%);
  }
  100% {
    clip-path: polygon(0 0, 100% 0, 100% 100%, 0 100%);
    transform: translateY(0%);
  }
}

@container (max-width: 499px) {
  .active-size-single-line .chevron {
    display: none;
  }

  .active-size-single-line .text-container {
    grid-template-areas: "title description date";
    grid-template-columns: minmax(0, min-content) 1fr min-content;
  }
}

@container (max-width: 450px) {
  .active-size-single-line .date-container {
    display: none;
  }

  .active-size-single-line .text-container {
    grid-template-areas: "title description";
    grid-template-columns: minmax(0, min-content) 1fr;
  }
}

@container (max-width: 400px) {
  .active-size-single-line .title-container {
    display: none;
  }

  .active-size-single-line .text-container {
    grid-template-areas: "description";
    grid-template-columns: minmax(0, min-content) 1fr;
  }
}

:host([animateintro]) {
  display: block;
  animation: enter 100ms linear forwards;
  will-change: clip-path, transform;
}
`;var Ka=Object.defineProperty,Ya=Object.getOwnPropertyDescriptor,et=(a,e,t,o)=>{for(var r=o>1?void 0:o?Ya(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Ka(e,t,r),r},ur=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M18 9.41L16.59 8L12 12.58L7.41 8L6 9.41L12 15.41L18 9.41Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M18 9.41L16.59 8L12 12.58L7.41 8L6 9.41L12 15.41L18 9.41Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};ur.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;et([n({type:Boolean})],ur.prototype,"useCssColor",2);ur=et([h("obi-chevron-down-google")],ur);var Ja=Object.defineProperty,Xa=Object.getOwnPropertyDescriptor,rt=(a,e,t,o)=>{for(var r=o>1?void 0:o?Xa(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Ja(e,t,r),r},vr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M6 14.0002L7.41 15.4102L12 10.8302L16.59 15.4102L18 14.0002L12 8.00016L6 14.0002Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M6 14.0002L7.41 15.4102L12 10.8302L16.59 15.4102L18 14.0002L12 8.00016L6 14.0002Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};vr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;rt([n({type:Boolean})],vr.prototype,"useCssColor",2);vr=rt([h("obi-chevron-up-google")],vr);var Qa=Object.defineProperty,ei=Object.getOwnPropertyDescriptor,ot=(a,e,t,o)=>{for(var r=o>1?void 0:o?ei(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Qa(e,t,r),r},br=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M18 23C16.6167 23 15.4375 22.5125 14.4625 21.5375C13.4875 20.5625 13 19.3833 13 18C13 16.6167 13.4875 15.4375 14.4625 14.4625C15.4375 13.4875 16.6167 13 18 13C19.3833 13 20.5625 13.4875 21.5375 14.4625C22.5125 15.4375 23 16.6167 23 18C23 19.3833 22.5125 20.5625 21.5375 21.5375C20.5625 22.5125 19.3833 23 18 23ZM20.35 19.65L19.65 20.35L17.5 18.2V15H18.5V17.8L20.35 19.65Z" fill="currentColor"/>
<path d="M4 17V19H11.5764C11.5261 18.674 11.5 18.3401 11.5 18C11.5 17.6599 11.5261 17.326 11.5764 17H8V10C8 8.9 8.39167 7.95833 9.175 7.175C9.95833 6.39167 10.9 6 12 6C13.1 6 14.0417 6.39167 14.825 7.175C15.6083 7.95833 16 8.9 16 10V11.8135C16.6301 11.61 17.3022 11.5 18 11.5V10C18 8.61667 17.5833 7.3875 16.75 6.3125C15.9167 5.2375 14.8333 4.53333 13.5 4.2V3.5C13.5 3.08333 13.3542 2.72917 13.0625 2.4375C12.7708 2.14583 12.4167 2 12 2C11.5833 2 11.2292 2.14583 10.9375 2.4375C10.6458 2.72917 10.5 3.08333 10.5 3.5V4.2C9.16667 4.53333 8.08333 5.2375 7.25 6.3125C6.41667 7.3875 6 8.61667 6 10V17H4Z" fill="currentColor"/>
<path d="M11.8135 20C12.0307 20.6723 12.3545 21.2968 12.7649 21.8534C12.5297 21.9511 12.2747 22 12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H11.8135Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M18 23C16.6167 23 15.4375 22.5125 14.4625 21.5375C13.4875 20.5625 13 19.3833 13 18C13 16.6167 13.4875 15.4375 14.4625 14.4625C15.4375 13.4875 16.6167 13 18 13C19.3833 13 20.5625 13.4875 21.5375 14.4625C22.5125 15.4375 23 16.6167 23 18C23 19.3833 22.5125 20.5625 21.5375 21.5375C20.5625 22.5125 19.3833 23 18 23ZM20.35 19.65L19.65 20.35L17.5 18.2V15H18.5V17.8L20.35 19.65Z" style="fill: var(--element-active-color)"/>
<path d="M4 17V19H11.5764C11.5261 18.674 11.5 18.3401 11.5 18C11.5 17.6599 11.5261 17.326 11.5764 17H8V10C8 8.9 8.39167 7.95833 9.175 7.175C9.95833 6.39167 10.9 6 12 6C13.1 6 14.0417 6.39167 14.825 7.175C15.6083 7.95833 16 8.9 16 10V11.8135C16.6301 11.61 17.3022 11.5 18 11.5V10C18 8.61667 17.5833 7.3875 16.75 6.3125C15.9167 5.2375 14.8333 4.53333 13.5 4.2V3.5C13.5 3.08333 13.3542 2.72917 13.0625 2.4375C12.7708 2.14583 12.4167 2 12 2C11.5833 2 11.2292 2.14583 10.9375 2.4375C10.6458 2.72917 10.5 3.08333 10.5 3.5V4.2C9.16667 4.53333 8.08333 5.2375 7.25 6.3125C6.41667 7.3875 6 8.61667 6 10V17H4Z" style="fill: var(--element-active-color)"/>
<path d="M11.8135 20C12.0307 20.6723 12.3545 21.2968 12.7649 21.8534C12.5297 21.9511 12.2747 22 12 22C11.45 22 10.9792 21.8042 10.5875 21.4125C10.1958 21.0208 10 20.55 10 20H11.8135Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};br.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;ot([n({type:Boolean})],br.prototype,"useCssColor",2);br=ot([h("obi-alerts-shelf")],br);var ri=Object.defineProperty,oi=Object.getOwnPropertyDescriptor,P=(a,e,t,o)=>{for(var r=o>1?void 0:o?oi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ri(e,t,r),r},Wr=(a=>(a.SingleLine="single-line",a.DoubleLine="double-line",a))(Wr||{}),z=class extends d{constructor(){super(...arguments),this.size="single-line",this.stackVertical=!1,this.enhancedIcon=!1,this.open=!1,this.title="",this.description="",this.day="",this.time="",this.primaryActionLabel="",this.secondaryActionLabel="",this.hasPrimaryIcon=!1,this.hasSecondaryIcon=!1,this.hasTrailingIcon=!1,this.isShelved=!1,this.hasActionLabelSlot=!1}get activeSize(){return this.open?"multi-line":this.size}get hasTimestamp(){return this.time!==""||this.day!==""}get hasDay(){return this.day!==""}get hasPrimaryAction(){return this.primaryActionLabel!==""||this.hasActionLabelSlot}get hasSecondaryAction(){return this.secondaryActionLabel!==""}get isVertical(){return this.stackVertical}handleKeyDown(a){a.target===a.currentTarget&&(a.key==="Enter"||a.key===" ")&&(a.preventDefault(),this.handleMessageClick())}handleMessageClick(){this.open=!this.open,this.dispatchEvent(new CustomEvent("message-click",{detail:{open:this.open},bubbles:!0,composed:!0}))}handlePrimaryActionClick(a){a.stopPropagation(),this.dispatchEvent(new CustomEvent("primary-action-click",{bubbles:!0,composed:!0}))}handleSecondaryActionClick(a){a.stopPropagation(),this.dispatchEvent(new CustomEvent("secondary-action-click",{bubbles:!0,composed:!0}))}render(){return s`
      <div
        class=${$({wrapper:!0,["active-size-"+this.activeSize]:!0,["size-"+this.size]:!0,"enhanced-icon":this.enhancedIcon,"has-date":this.hasTimestamp,"stack-vertical":this.stackVertical,"stack-horizontal":!this.stackVertical})}
        role="button"
        tabindex="0"
        @click=${this.handleMessageClick}
        @keydown=${this.handleKeyDown}
      >
        <div class="content-container">
          <div class="icon-container">
            ${this.isShelved?s`<div class="icon">
                  <obi-alerts-shelf></obi-alerts-shelf>
                </div>`:g}
            ${this.hasPrimaryIcon?s`<div class="icon primary">
                  <slot name="primary-icon"></slot>
                </div>`:g}
            ${this.hasSecondaryIcon?s`<div class="icon secondary">
                  <slot name="secondary-icon"></slot>
                </div>`:g}
          </div>
          <div class="text-container">
            <div class="title-container">
              <slot name="title">${this.title}</slot>
            </div>
            <div class="description-container">
              <slot name="description">${this.description}</slot>
            </div>
            ${this.hasTimestamp?s`<div class="date-container">
                  ${this.hasDay?s`<span>${this.day}</span>`:g}
                  <span>${this.time}</span>
                </div>`:g}
            <div class="chevron">
              ${this.open?s`<obi-chevron-up-google></obi-chevron-up-google>`:s`<obi-chevron-down-google></obi-chevron-down-google>`}
            </div>
          </div>
        </div>
        ${this.hasPrimaryAction||this.hasSecondaryAction||this.hasTrailingIcon&&!this.isVertical?s`<div class="action-button-container" part="action-container">
              ${this.hasSecondaryAction?s`<obc-button
                    variant="normal"
                    .fullWidth=${this.isVertical}
                    @click=${this.handleSecondaryActionClick}
                  >
                    ${this.secondaryActionLabel}
                  </obc-button>`:g}
              ${this.hasPrimaryAction?s`<obc-button
                    variant="normal"
                    .fullWidth=${this.isVertical}
                    @click=${this.handlePrimaryActionClick}
                  >
                    ${this.hasActionLabelSlot?s`<slot name="action-label"></slot>`:this.primaryActionLabel}
                  </obc-button>`:g}
              ${this.hasTrailingIcon&&!this.isVertical?s`<div class="trailing-icon" part="trailing-icon">
                    <slot name="trailing-icon"></slot>
                  </div>`:g}
            </div>`:g}
      </div>
    `}};z.styles=x(Qo);P([n({type:String})],z.prototype,"size",2);P([n({type:Boolean})],z.prototype,"stackVertical",2);P([n({type:Boolean})],z.prototype,"enhancedIcon",2);P([n({type:Boolean})],z.prototype,"open",2);P([n({type:String})],z.prototype,"title",2);P([n({type:String})],z.prototype,"description",2);P([n({type:String})],z.prototype,"day",2);P([n({type:String})],z.prototype,"time",2);P([n({type:String})],z.prototype,"primaryActionLabel",2);P([n({type:String})],z.prototype,"secondaryActionLabel",2);P([n({type:Boolean})],z.prototype,"hasPrimaryIcon",2);P([n({type:Boolean})],z.prototype,"hasSecondaryIcon",2);P([n({type:Boolean})],z.prototype,"hasTrailingIcon",2);P([n({type:Boolean})],z.prototype,"isShelved",2);P([n({type:Boolean})],z.prototype,"hasActionLabelSlot",2);z=P([h("obc-message-menu-item")],z);var qr=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M1.11648 20.5339L11.1158 1.53427C11.4907 0.821889 12.5105 0.821913 12.8854 1.53432L22.8835 20.5339C23.234 21.1999 22.7512 22 21.9987 22L2.00128 22C1.24879 22 0.765943 21.1999 1.11648 20.5339Z" style="fill: var(--alert-alarm-color)"/>
<path fill-rule="evenodd" clip-rule="evenodd" d="M17.2071 12.7071L10 19.9142L5.79291 15.7071L7.20712 14.2928L10 17.0857L15.7929 11.2928L17.2071 12.7071Z" style="fill: var(--on-alarm-color)"/>
</svg>
`,ad=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M12.0006 2.00026L2.00141 20.9996L21.9987 21L12.0006 2.00026ZM11.1158 1.53427L1.11648 20.5338C0.765943 21.1999 1.24879 22 2.00128 22L21.9987 22C22.7512 22 23.234 21.1999 22.8835 20.5339L12.8854 1.53432C12.5105 0.821913 11.4907 0.821889 11.1158 1.53427Z" style="fill: var(--element-active-color)"/>
<path fill-rule="evenodd" clip-rule="evenodd" d="M17.2071 12.7071L10 19.9142L5.79291 15.7071L7.20712 14.2928L10 17.0857L15.7929 11.2928L17.2071 12.7071Z" style="fill: var(--element-active-color)"/>
</svg>`;var Gr=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M22 12C22 17.5228 17.5228 22 12 22C6.47715 22 2 17.5228 2 12C2 6.47715 6.47715 2 12 2C17.5228 2 22 6.47715 22 12Z" style="fill: var(--alert-warning-color)"/>
<path fill-rule="evenodd" clip-rule="evenodd" d="M18.2071 9.20706L10.5 16.9142L5.79291 12.2071L7.20712 10.7928L10.5 14.0857L16.7929 7.79285L18.2071 9.20706Z" style="fill: var(--on-warning-active-color)"/>
</svg>
`,nd=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M12 21C16.9706 21 21 16.9706 21 12C21 7.02944 16.9706 3 12 3C7.02944 3 3 7.02944 3 12C3 16.9706 7.02944 21 12 21ZM12 22C17.5228 22 22 17.5228 22 12C22 6.47715 17.5228 2 12 2C6.47715 2 2 6.47715 2 12C2 17.5228 6.47715 22 12 22Z" style="fill: var(--element-active-color)"/>
<path fill-rule="evenodd" clip-rule="evenodd" d="M18.2071 9.20706L10.5 16.9142L5.79291 12.2071L7.20712 10.7928L10.5 14.0857L16.7929 7.79285L18.2071 9.20706Z" style="fill: var(--element-active-color)"/>
</svg>`;var tt=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M1.11648 20.5339L11.1158 1.53427C11.4907 0.821889 12.5105 0.821913 12.8854 1.53432L22.8835 20.5339C23.234 21.1999 22.7512 22 21.9987 22L2.00128 22C1.24879 22 0.765943 21.1999 1.11648 20.5339Z" style="fill: var(--alert-alarm-color)"/>
<path d="M9.40418 9.40624L8.34559 10.4648L10.3807 12.4999H8.3C8.01997 12.4999 7.87996 12.4999 7.773 12.5544C7.67892 12.6024 7.60243 12.6789 7.5545 12.7729C7.5 12.8799 7.5 13.0199 7.5 13.2999V15.6999C7.5 15.98 7.5 16.12 7.5545 16.2269C7.60243 16.321 7.67892 16.3975 7.773 16.4454C7.87996 16.4999 8.01997 16.4999 8.3 16.4999H10.6686C10.7909 16.4999 10.8521 16.4999 10.9096 16.5137C10.9606 16.526 11.0094 16.5462 11.0541 16.5736C11.1046 16.6045 11.1478 16.6478 11.2343 16.7342L13.6343 19.1342C14.0627 19.5626 14.2769 19.7768 14.4608 19.7913C14.6203 19.8038 14.7763 19.7393 14.8802 19.6175C15 19.4773 15 19.1744 15 18.5686V17.1192L17.538 19.6572L18.5966 18.5986L9.40418 9.40624Z" style="fill: var(--on-alarm-active-color)"/>
<path d="M15 12.8807V10.4313C15 9.82548 15 9.52257 14.8802 9.38231C14.7763 9.26061 14.6203 9.19602 14.4608 9.20858C14.2769 9.22305 14.0627 9.43724 13.6343 9.86561L12.8096 10.6903L15 12.8807Z" style="fill: var(--on-alarm-active-color)"/>
</svg>
`,at=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M21.9986 20.9996L12.0006 2.00026L2.00141 20.9996L21.9986 20.9996ZM11.1158 1.53427L1.11648 20.5339C0.765943 21.1999 1.24879 22 2.00128 22L21.9987 22C22.7512 22 23.234 21.1999 22.8835 20.5339L12.8854 1.53432C12.5105 0.821913 11.4907 0.821889 11.1158 1.53427Z" style="fill: var(--element-active-color)"/>
<path d="M9.40418 9.40624L8.34559 10.4648L10.3807 12.4999H8.3C8.01997 12.4999 7.87996 12.4999 7.773 12.5544C7.67892 12.6024 7.60243 12.6789 7.5545 12.7729C7.5 12.8799 7.5 13.0199 7.5 13.2999V15.6999C7.5 15.98 7.5 16.12 7.5545 16.2269C7.60243 16.321 7.67892 16.3975 7.773 16.4454C7.87996 16.4999 8.01997 16.4999 8.3 16.4999H10.6686C10.7909 16.4999 10.8521 16.4999 10.9096 16.5137C10.9606 16.526 11.0094 16.5462 11.0541 16.5736C11.1046 16.6045 11.1478 16.6478 11.2343 16.7342L13.6343 19.1342C14.0627 19.5626 14.2769 19.7768 14.4608 19.7913C14.6203 19.8038 14.7763 19.7393 14.8802 19.6175C15 19.4773 15 19.1744 15 18.5686V17.1192L17.538 19.6572L18.5966 18.5986L9.40418 9.40624Z" style="fill: var(--element-active-color)"/>
<path d="M15 12.8807V10.4313C15 9.82548 15 9.52257 14.8802 9.38231C14.7763 9.2606 14.6203 9.19602 14.4608 9.20858C14.2769 9.22305 14.0627 9.43724 13.6343 9.86561L12.8096 10.6903L15 12.8807Z" style="fill: var(--element-active-color)"/>
</svg>`;var it=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M22 12C22 17.5228 17.5228 22 12 22C6.47715 22 2 17.5228 2 12C2 6.47715 6.47715 2 12 2C17.5228 2 22 6.47715 22 12Z" style="fill: var(--alert-warning-color)"/>
<path d="M8.876 6.68796L7.81255 5.62451L6.75189 6.68517L10.0666 9.99993H8.29999C8.01997 9.99993 7.87995 9.99993 7.773 10.0544C7.67892 10.1024 7.60243 10.1789 7.55449 10.2729C7.49999 10.3799 7.49999 10.5199 7.49999 10.7999V13.1999C7.49999 13.48 7.49999 13.62 7.55449 13.7269C7.60243 13.821 7.67892 13.8975 7.773 13.9454C7.87995 13.9999 8.01997 13.9999 8.29999 13.9999H10.6686C10.7909 13.9999 10.8521 13.9999 10.9096 14.0137C10.9606 14.026 11.0094 14.0462 11.0541 14.0736C11.1046 14.1045 11.1478 14.1478 11.2343 14.2342L13.6343 16.6342C14.0627 17.0626 14.2769 17.2768 14.4608 17.2913C14.6203 17.3038 14.7762 17.2393 14.8802 17.1175C15 16.9773 15 16.6744 15 16.0686V14.9333L17.3585 17.2918L18.4192 16.2311L18.0684 15.8803L18.067 15.8817L8.87464 6.68932L8.876 6.68796Z" style="fill: var(--on-warning-active-color)"/>
<path d="M15 10.6933V7.9313C15 7.32548 15 7.02257 14.8802 6.88231C14.7762 6.7606 14.6203 6.69602 14.4608 6.70858C14.2769 6.72305 14.0627 6.93724 13.6343 7.36561L12.6533 8.34664L15 10.6933Z" style="fill: var(--on-warning-active-color)"/>
</svg>
`,lt=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M12 21C16.9706 21 21 16.9706 21 12C21 7.02944 16.9706 3 12 3C7.02944 3 3 7.02944 3 12C3 16.9706 7.02944 21 12 21ZM12 22C17.5228 22 22 17.5228 22 12C22 6.47715 17.5228 2 12 2C6.47715 2 2 6.47715 2 12C2 17.5228 6.47715 22 12 22Z" style="fill: var(--element-active-color)"/>
<path d="M8.876 6.68796L7.81255 5.62451L6.75189 6.68517L10.0666 9.99993H8.29999C8.01997 9.99993 7.87995 9.99993 7.773 10.0544C7.67892 10.1024 7.60243 10.1789 7.55449 10.2729C7.49999 10.3799 7.49999 10.5199 7.49999 10.7999V13.1999C7.49999 13.48 7.49999 13.62 7.55449 13.7269C7.60243 13.821 7.67892 13.8975 7.773 13.9454C7.87995 13.9999 8.01997 13.9999 8.29999 13.9999H10.6686C10.7909 13.9999 10.8521 13.9999 10.9096 14.0137C10.9606 14.026 11.0094 14.0462 11.0541 14.0736C11.1046 14.1045 11.1478 14.1478 11.2343 14.2342L13.6343 16.6342C14.0627 17.0626 14.2769 17.2768 14.4608 17.2913C14.6203 17.3038 14.7762 17.2393 14.8802 17.1175C15 16.9773 15 16.6744 15 16.0686V14.9333L17.3585 17.2918L18.4192 16.2311L18.0684 15.8803L18.067 15.8817L8.87464 6.68932L8.876 6.68796Z" style="fill: var(--element-active-color)"/>
<path d="M15 10.6933V7.9313C15 7.32548 15 7.02257 14.8802 6.88231C14.7762 6.7606 14.6203 6.69602 14.4608 6.70858C14.2769 6.72305 14.0627 6.93724 13.6343 7.36561L12.6533 8.34664L15 10.6933Z" style="fill: var(--element-active-color)"/>
</svg>`;var nt=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M1.11648 20.5339L11.1158 1.53427C11.4907 0.821889 12.5105 0.821913 12.8854 1.53432L22.8835 20.5339C23.234 21.1999 22.7512 22 21.9987 22L2.00128 22C1.24879 22 0.765943 21.1999 1.11648 20.5339Z" style="fill: var(--alert-alarm-color)"/>
<path d="M7.5 15.7V13.3C7.5 13.02 7.5 12.88 7.5545 12.7731C7.60243 12.679 7.67892 12.6025 7.773 12.5545C7.87996 12.5 8.01997 12.5 8.3 12.5H10.6686C10.7909 12.5 10.8521 12.5 10.9096 12.4862C10.9606 12.474 11.0094 12.4538 11.0541 12.4264C11.1046 12.3954 11.1478 12.3522 11.2343 12.2657L13.6343 9.86573C14.0627 9.43736 14.2769 9.22317 14.4608 9.2087C14.6203 9.19614 14.7763 9.26073 14.8802 9.38243C15 9.5227 15 9.8256 15 10.4314V18.5687C15 19.1745 15 19.4774 14.8802 19.6177C14.7763 19.7394 14.6203 19.804 14.4608 19.7914C14.2769 19.7769 14.0627 19.5627 13.6343 19.1344L11.2343 16.7344C11.1478 16.6479 11.1046 16.6047 11.0541 16.5737C11.0094 16.5463 10.9606 16.5261 10.9096 16.5139C10.8521 16.5 10.7909 16.5 10.6686 16.5H8.3C8.01997 16.5 7.87996 16.5 7.773 16.4456C7.67892 16.3976 7.60243 16.3211 7.5545 16.227C7.5 16.1201 7.5 15.9801 7.5 15.7Z" fill="var(--on-alarm-color)"/>
</svg>
`,st=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M21.9986 20.9996L12.0006 2.00026L2.00141 20.9996L21.9986 20.9996ZM11.1158 1.53427L1.11648 20.5339C0.765943 21.1999 1.24879 22 2.00128 22L21.9987 22C22.7512 22 23.234 21.1999 22.8835 20.5339L12.8854 1.53432C12.5105 0.821913 11.4907 0.821889 11.1158 1.53427Z" style="fill: var(--element-active-color)"/>
<path d="M7.5 15.7V13.3C7.5 13.02 7.5 12.88 7.5545 12.7731C7.60243 12.679 7.67892 12.6025 7.773 12.5545C7.87996 12.5 8.01997 12.5 8.3 12.5H11L13.6343 9.86574C14.0627 9.43736 14.2769 9.22317 14.4608 9.2087C14.6203 9.19614 14.7763 9.26073 14.8802 9.38243C15 9.5227 15 9.8256 15 10.4314V18.5687C15 19.1745 15 19.4774 14.8802 19.6177C14.7763 19.7394 14.6203 19.804 14.4608 19.7914C14.2769 19.7769 14.0627 19.5627 13.6343 19.1344L11 16.5H8.3C8.01997 16.5 7.87996 16.5 7.773 16.4456C7.67892 16.3976 7.60243 16.3211 7.5545 16.227C7.5 16.1201 7.5 15.9801 7.5 15.7Z" style="fill: var(--element-active-color)"/>
</svg>`;var ct=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M22 12C22 17.5228 17.5228 22 12 22C6.47715 22 2 17.5228 2 12C2 6.47715 6.47715 2 12 2C17.5228 2 22 6.47715 22 12Z" style="fill: var(--alert-warning-color)"/>
<path d="M7.5 13.1999V10.7999C7.5 10.5199 7.5 10.3799 7.5545 10.2729C7.60243 10.1789 7.67892 10.1024 7.773 10.0544C7.87996 9.99993 8.01997 9.99993 8.3 9.99993H10.6686C10.7909 9.99993 10.8521 9.99993 10.9096 9.98611C10.9606 9.97386 11.0094 9.95366 11.0541 9.92625C11.1046 9.89533 11.1478 9.85209 11.2343 9.76561L13.6343 7.36561C14.0627 6.93724 14.2769 6.72305 14.4608 6.70858C14.6203 6.69602 14.7763 6.76061 14.8802 6.88231C15 7.02257 15 7.32548 15 7.9313V16.0686C15 16.6744 15 16.9773 14.8802 17.1175C14.7763 17.2392 14.6203 17.3038 14.4608 17.2913C14.2769 17.2768 14.0627 17.0626 13.6343 16.6342L11.2343 14.2342C11.1478 14.1478 11.1046 14.1045 11.0541 14.0736C11.0094 14.0462 10.9606 14.026 10.9096 14.0137C10.8521 13.9999 10.7909 13.9999 10.6686 13.9999H8.3C8.01997 13.9999 7.87996 13.9999 7.773 13.9454C7.67892 13.8975 7.60243 13.821 7.5545 13.7269C7.5 13.62 7.5 13.48 7.5 13.1999Z" style="fill: var(--on-warning-active-color)"/>
</svg>
`,dt=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M12 21C16.9706 21 21 16.9706 21 12C21 7.02944 16.9706 3 12 3C7.02944 3 3 7.02944 3 12C3 16.9706 7.02944 21 12 21ZM12 22C17.5228 22 22 17.5228 22 12C22 6.47715 17.5228 2 12 2C6.47715 2 2 6.47715 2 12C2 17.5228 6.47715 22 12 22Z" style="fill: var(--element-active-color)"/>
<path d="M7.5 13.1999V10.7999C7.5 10.5199 7.5 10.3799 7.5545 10.2729C7.60243 10.1789 7.67892 10.1024 7.773 10.0544C7.87996 9.99993 8.01997 9.99993 8.3 9.99993H11L13.6343 7.36561C14.0627 6.93724 14.2769 6.72305 14.4608 6.70858C14.6203 6.69602 14.7763 6.7606 14.8802 6.88231C15 7.02257 15 7.32548 15 7.9313V16.0686C15 16.6744 15 16.9773 14.8802 17.1175C14.7763 17.2392 14.6203 17.3038 14.4608 17.2913C14.2769 17.2768 14.0627 17.0626 13.6343 16.6342L11 13.9999H8.3C8.01997 13.9999 7.87996 13.9999 7.773 13.9454C7.67892 13.8975 7.60243 13.821 7.5545 13.7269C7.5 13.62 7.5 13.48 7.5 13.1999Z" style="fill: var(--element-active-color)"/>
</svg>`;var ti=Object.defineProperty,ai=Object.getOwnPropertyDescriptor,pt=(a,e,t,o)=>{for(var r=o>1?void 0:o?ai(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ti(e,t,r),r},gr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M4 2C2.89543 2 2 2.89543 2 4V20C2 21.1046 2.89543 22 4 22H20C21.1046 22 22 21.1046 22 20V4C22 2.89543 21.1046 2 20 2H4Z" fill="currentColor"/>
<path d="M4 2.5H20C20.8284 2.5 21.5 3.17157 21.5 4V20C21.5 20.8284 20.8284 21.5 20 21.5H4C3.17157 21.5 2.5 20.8284 2.5 20V4C2.5 3.17157 3.17157 2.5 4 2.5Z" stroke="#B38700"/>
<path d="M11 14V6H13V14H11Z" fill="currentColor"/>
<path d="M13 16H11V18H13V16Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M4 2C2.89543 2 2 2.89543 2 4V20C2 21.1046 2.89543 22 4 22H20C21.1046 22 22 21.1046 22 20V4C22 2.89543 21.1046 2 20 2H4Z" style="fill: var(--alert-caution-color)"/>
<path d="M4 2.5H20C20.8284 2.5 21.5 3.17157 21.5 4V20C21.5 20.8284 20.8284 21.5 20 21.5H4C3.17157 21.5 2.5 20.8284 2.5 20V4C2.5 3.17157 3.17157 2.5 4 2.5Z" style="stroke: var(--alert-caution-outline-color)"/>
<path d="M11 14V6H13V14H11Z" style="fill: var(--on-caution-active-color)"/>
<path d="M13 16H11V18H13V16Z" style="fill: var(--on-caution-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};gr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;pt([n({type:Boolean})],gr.prototype,"useCssColor",2);gr=pt([h("obi-caution-color-iec")],gr);var ii=Object.defineProperty,li=Object.getOwnPropertyDescriptor,ht=(a,e,t,o)=>{for(var r=o>1?void 0:o?li(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ii(e,t,r),r},mr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M11.9947 5.05318L4.19618 19.0333H19.7886L11.9947 5.05318ZM2.11772 18.6539L10.5975 3.45245C11.0541 2.63399 11.2824 2.22476 11.5829 2.08884C11.845 1.97035 12.1453 1.97039 12.4073 2.08895C12.7078 2.22495 12.936 2.63423 13.3923 3.45281L21.8671 18.6542C22.3033 19.4367 22.5215 19.828 22.4844 20.1483C22.452 20.4277 22.3035 20.6806 22.0752 20.845C21.8134 21.0333 21.3655 21.0333 20.4696 21.0333H3.51502C2.61888 21.0333 2.17081 21.0333 1.90908 20.8449C1.68073 20.6806 1.53219 20.4276 1.49989 20.1481C1.46287 19.8278 1.68115 19.4365 2.11772 18.6539Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M11.9947 5.05318L4.19618 19.0333H19.7886L11.9947 5.05318ZM2.11772 18.6539L10.5975 3.45245C11.0541 2.63399 11.2824 2.22476 11.5829 2.08884C11.845 1.97035 12.1453 1.97039 12.4073 2.08895C12.7078 2.22495 12.936 2.63423 13.3923 3.45281L21.8671 18.6542C22.3033 19.4367 22.5215 19.828 22.4844 20.1483C22.452 20.4277 22.3035 20.6806 22.0752 20.845C21.8134 21.0333 21.3655 21.0333 20.4696 21.0333H3.51502C2.61888 21.0333 2.17081 21.0333 1.90908 20.8449C1.68073 20.6806 1.53219 20.4276 1.49989 20.1481C1.46287 19.8278 1.68115 19.4365 2.11772 18.6539Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};mr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;ht([n({type:Boolean})],mr.prototype,"useCssColor",2);mr=ht([h("obi-alarm-badge-outline")],mr);var ni=Object.defineProperty,si=Object.getOwnPropertyDescriptor,ut=(a,e,t,o)=>{for(var r=o>1?void 0:o?si(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ni(e,t,r),r},fr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M12 20C16.4183 20 20 16.4183 20 12C20 7.58172 16.4183 4 12 4C7.58172 4 4 7.58172 4 12C4 16.4183 7.58172 20 12 20ZM12 22C17.5228 22 22 17.5228 22 12C22 6.47715 17.5228 2 12 2C6.47715 2 2 6.47715 2 12C2 17.5228 6.47715 22 12 22Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M12 20C16.4183 20 20 16.4183 20 12C20 7.58172 16.4183 4 12 4C7.58172 4 4 7.58172 4 12C4 16.4183 7.58172 20 12 20ZM12 22C17.5228 22 22 17.5228 22 12C22 6.47715 17.5228 2 12 2C6.47715 2 2 6.47715 2 12C2 17.5228 6.47715 22 12 22Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};fr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;ut([n({type:Boolean})],fr.prototype,"useCssColor",2);fr=ut([h("obi-warning-badge-outline")],fr);var ci=Object.defineProperty,di=Object.getOwnPropertyDescriptor,vt=(a,e,t,o)=>{for(var r=o>1?void 0:o?di(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ci(e,t,r),r},wr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M5 5V19H19V5H5ZM3.10899 3.54601C3 3.75992 3 4.03995 3 4.6V19.4C3 19.9601 3 20.2401 3.10899 20.454C3.20487 20.6422 3.35785 20.7951 3.54601 20.891C3.75992 21 4.03995 21 4.6 21H19.4C19.9601 21 20.2401 21 20.454 20.891C20.6422 20.7951 20.7951 20.6422 20.891 20.454C21 20.2401 21 19.9601 21 19.4V4.6C21 4.03995 21 3.75992 20.891 3.54601C20.7951 3.35785 20.6422 3.20487 20.454 3.10899C20.2401 3 19.9601 3 19.4 3H4.6C4.03995 3 3.75992 3 3.54601 3.10899C3.35785 3.20487 3.20487 3.35785 3.10899 3.54601Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path fill-rule="evenodd" clip-rule="evenodd" d="M5 5V19H19V5H5ZM3.10899 3.54601C3 3.75992 3 4.03995 3 4.6V19.4C3 19.9601 3 20.2401 3.10899 20.454C3.20487 20.6422 3.35785 20.7951 3.54601 20.891C3.75992 21 4.03995 21 4.6 21H19.4C19.9601 21 20.2401 21 20.454 20.891C20.6422 20.7951 20.7951 20.6422 20.891 20.454C21 20.2401 21 19.9601 21 19.4V4.6C21 4.03995 21 3.75992 20.891 3.54601C20.7951 3.35785 20.6422 3.20487 20.454 3.10899C20.2401 3 19.9601 3 19.4 3H4.6C4.03995 3 3.75992 3 3.54601 3.10899C3.35785 3.20487 3.20487 3.35785 3.10899 3.54601Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};wr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;vt([n({type:Boolean})],wr.prototype,"useCssColor",2);wr=vt([h("obi-caution-badge-outline")],wr);var pi=Object.defineProperty,hi=Object.getOwnPropertyDescriptor,Ae=(a,e,t,o)=>{for(var r=o>1?void 0:o?hi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&pi(e,t,r),r},xe={"alarm-silenced":{a:tt,b:at},"alarm-unack":{a:nt,b:st},"alarm-rectified":{a:qr,b:qr},"warning-unack":{a:ct,b:dt},"warning-rectified":{a:Gr,b:Gr},"warning-silenced":{a:it,b:lt}},ue=class extends d{get icon(){return this.type===A.Alarm?this.active===!1?xe["alarm-rectified"]:this.acknowledged?xe["alarm-silenced"]:xe["alarm-unack"]:this.active===!1?xe["warning-rectified"]:this.acknowledged?xe["warning-silenced"]:xe["warning-unack"]}render(){if(!this.type)return s`<div>No alarm</div>`;let a;if(this.outline)switch(this.type){case A.Alarm:a=s`<obi-alarm-badge-outline></obi-alarm-badge-outline>`;break;case A.Warning:a=s`<obi-warning-badge-outline></obi-warning-badge-outline>`;break;case A.Caution:a=s`<obi-caution-badge-outline></obi-caution-badge-outline>`;break}else if(this.type===A.Caution)a=s`<obi-caution-color-iec usecsscolor></obi-caution-color-iec>`;else if([A.Alarm,A.Warning].includes(this.type)){let e=this.icon,t=this.type===A.Warning;return s`
        <div
          class=${$({wrapper:!0,warning:t})}
        >
          <span class="a">${e.a}</span>
          <span class="b">${e.b}</span>
        </div>
      `}else return s`<div>No alarm</div>`;return s`<div class="wrapper">${a}</div>`}};ue.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      position: relative;
    }
    .wrapper svg {
      height: 100%;
      width: 100%;
      position: absolute;
      top: 0;
      left: 0;
    }

    :not(.warning) {
      .a {
        opacity: var(--alarm-blink-on);
      }

      .b {
        opacity: var(--alarm-blink-off);
      }
    }

    .warning {
      .a {
        opacity: var(--warning-blink-on);
      }

      .b {
        opacity: var(--warning-blink-off);
      }
    }
  `;Ae([n({type:String})],ue.prototype,"type",2);Ae([n({type:Boolean})],ue.prototype,"acknowledged",2);Ae([n({type:Boolean})],ue.prototype,"active",2);Ae([n({type:Boolean})],ue.prototype,"outline",2);ue=Ae([h("obc-alert-icon")],ue);var ui=Object.defineProperty,vi=Object.getOwnPropertyDescriptor,bt=(a,e,t,o)=>{for(var r=o>1?void 0:o?vi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ui(e,t,r),r},yr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<mask id="path-1-inside-1_2002_1087" fill="currentColor">
<path d="M1.11648 20.5339L11.1158 1.53427C11.4907 0.821889 12.5105 0.821913 12.8854 1.53432L22.8835 20.5339C23.234 21.1999 22.7512 22 21.9987 22L2.00128 22C1.24879 22 0.765943 21.1999 1.11648 20.5339Z"/>
</mask>
<path d="M1.11648 20.5339L11.1158 1.53427C11.4907 0.821889 12.5105 0.821913 12.8854 1.53432L22.8835 20.5339C23.234 21.1999 22.7512 22 21.9987 22L2.00128 22C1.24879 22 0.765943 21.1999 1.11648 20.5339Z" fill="currentColor"/>
<path d="M11.1158 1.53427L12.0007 2V2L11.1158 1.53427ZM1.11648 20.5339L2.00141 20.9996V20.9996L1.11648 20.5339ZM2.00128 22V23H2.00128L2.00128 22ZM21.9987 22V21H21.9987L21.9987 22ZM22.8835 20.5339L21.9986 20.9996H21.9986L22.8835 20.5339ZM12.8854 1.53432L13.7704 1.06863V1.06863L12.8854 1.53432ZM21.9987 22V23C23.5042 23 24.4692 21.3997 23.7685 20.0682L22.8835 20.5339L21.9986 20.9996L21.9987 21V22ZM1.11648 20.5339L0.231556 20.0681C-0.469216 21.3996 0.495789 23 2.00128 23V22V21L2.00141 20.9996L1.11648 20.5339ZM11.1158 1.53427L12.0007 2L12.0005 2L12.8854 1.53432L13.7704 1.06863C13.0206 -0.356171 10.9807 -0.356221 10.2309 1.06855L11.1158 1.53427ZM11.1158 1.53427L10.2309 1.06855L0.231556 20.0681L1.11648 20.5339L2.00141 20.9996L12.0007 2L11.1158 1.53427ZM21.9987 22L21.9987 21L2.00128 21L2.00128 22L2.00128 23L21.9987 23L21.9987 22ZM12.8854 1.53432L12.0005 2L21.9986 20.9996L22.8835 20.5339L23.7685 20.0682L13.7704 1.06863L12.8854 1.53432Z" fill="currentColor" mask="url(#path-1-inside-1_2002_1087)"/>
<path fill-rule="evenodd" clip-rule="evenodd" d="M10.6718 15.0001L6.52379 10.2595L7.5219 8.36304L12.0006 13.4815L16.479 8.36338L17.477 10.26L13.3294 15.0001L19.4543 22.0001L16.7968 22.0001L12.0006 16.5187L7.20441 22.0001L4.54688 22.0001L10.6718 15.0001Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<mask id="path-1-inside-1_2002_1087" style="fill: var(--on-alarm-color)">
<path d="M1.11648 20.5339L11.1158 1.53427C11.4907 0.821889 12.5105 0.821913 12.8854 1.53432L22.8835 20.5339C23.234 21.1999 22.7512 22 21.9987 22L2.00128 22C1.24879 22 0.765943 21.1999 1.11648 20.5339Z"/>
</mask>
<path d="M1.11648 20.5339L11.1158 1.53427C11.4907 0.821889 12.5105 0.821913 12.8854 1.53432L22.8835 20.5339C23.234 21.1999 22.7512 22 21.9987 22L2.00128 22C1.24879 22 0.765943 21.1999 1.11648 20.5339Z" style="fill: var(--alert-alarm-color)"/>
<path d="M11.1158 1.53427L12.0007 2V2L11.1158 1.53427ZM1.11648 20.5339L2.00141 20.9996V20.9996L1.11648 20.5339ZM2.00128 22V23H2.00128L2.00128 22ZM21.9987 22V21H21.9987L21.9987 22ZM22.8835 20.5339L21.9986 20.9996H21.9986L22.8835 20.5339ZM12.8854 1.53432L13.7704 1.06863V1.06863L12.8854 1.53432ZM21.9987 22V23C23.5042 23 24.4692 21.3997 23.7685 20.0682L22.8835 20.5339L21.9986 20.9996L21.9987 21V22ZM1.11648 20.5339L0.231556 20.0681C-0.469216 21.3996 0.495789 23 2.00128 23V22V21L2.00141 20.9996L1.11648 20.5339ZM11.1158 1.53427L12.0007 2L12.0005 2L12.8854 1.53432L13.7704 1.06863C13.0206 -0.356171 10.9807 -0.356221 10.2309 1.06855L11.1158 1.53427ZM11.1158 1.53427L10.2309 1.06855L0.231556 20.0681L1.11648 20.5339L2.00141 20.9996L12.0007 2L11.1158 1.53427ZM21.9987 22L21.9987 21L2.00128 21L2.00128 22L2.00128 23L21.9987 23L21.9987 22ZM12.8854 1.53432L12.0005 2L21.9986 20.9996L22.8835 20.5339L23.7685 20.0682L13.7704 1.06863L12.8854 1.53432Z" style="fill: var(--alert-alarm-outline-color)" mask="url(#path-1-inside-1_2002_1087)"/>
<path fill-rule="evenodd" clip-rule="evenodd" d="M10.6718 15.0001L6.52379 10.2595L7.5219 8.36304L12.0006 13.4815L16.479 8.36338L17.477 10.26L13.3294 15.0001L19.4543 22.0001L16.7968 22.0001L12.0006 16.5187L7.20441 22.0001L4.54688 22.0001L10.6718 15.0001Z" style="fill: var(--on-alarm-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};yr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;bt([n({type:Boolean})],yr.prototype,"useCssColor",2);yr=bt([h("obi-alarm-noack-iec")],yr);var bi=Object.defineProperty,gi=Object.getOwnPropertyDescriptor,gt=(a,e,t,o)=>{for(var r=o>1?void 0:o?gi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&bi(e,t,r),r},Cr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M12 2.5C17.2467 2.5 21.5 6.75329 21.5 12C21.5 17.2467 17.2467 21.5 12 21.5C6.75329 21.5 2.5 17.2467 2.5 12C2.5 6.75329 6.75329 2.5 12 2.5Z" fill="currentColor" stroke="#E96700"/>
<path d="M19.743 5.67138L13.4143 12.0001L19.743 18.3288C19.3198 18.8459 18.8459 19.3198 18.3288 19.743L12.0001 13.4143L5.67138 19.743C5.15426 19.3199 4.68032 18.8459 4.25715 18.3288L10.5859 12.0001L4.25708 5.67129C4.68024 5.15419 5.15419 4.68024 5.67129 4.25708L12.0001 10.5859L18.3288 4.25715C18.8459 4.68032 19.3199 5.15426 19.743 5.67138Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M12 2.5C17.2467 2.5 21.5 6.75329 21.5 12C21.5 17.2467 17.2467 21.5 12 21.5C6.75329 21.5 2.5 17.2467 2.5 12C2.5 6.75329 6.75329 2.5 12 2.5Z" style="fill: var(--alert-warning-color)" style="stroke: var(--alert-warning-outline-color)"/>
<path d="M19.743 5.67138L13.4143 12.0001L19.743 18.3288C19.3198 18.8459 18.8459 19.3198 18.3288 19.743L12.0001 13.4143L5.67138 19.743C5.15426 19.3199 4.68032 18.8459 4.25715 18.3288L10.5859 12.0001L4.25708 5.67129C4.68024 5.15419 5.15419 4.68024 5.67129 4.25708L12.0001 10.5859L18.3288 4.25715C18.8459 4.68032 19.3199 5.15426 19.743 5.67138Z" style="fill: var(--on-warning-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};Cr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;gt([n({type:Boolean})],Cr.prototype,"useCssColor",2);Cr=gt([h("obi-warning-noack-iec")],Cr);var mi=Object.defineProperty,fi=Object.getOwnPropertyDescriptor,K=(a,e,t,o)=>{for(var r=o>1?void 0:o?fi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&mi(e,t,r),r};var j=class extends d{constructor(){super(...arguments),this.hasIcon=!1,this.shelved=!1,this.title="",this.description="",this.day="",this.time="",this.status="unacknowledged",this.open=!1,this.size=Wr.SingleLine,this.animateIntro=!1}get primaryActionLabel(){return this.status==="unacknowledged"?"ACK":""}get hasTrailingIcon(){return this.status!=="unacknowledged"}handleMessageClick(){this.dispatchEvent(new CustomEvent("item-click")),this.open=!this.open}handleActionClick(){this.dispatchEvent(new CustomEvent("ack-click"))}render(){return s`
      <obc-message-menu-item
        .title=${this.title}
        .description=${this.description}
        .day=${this.day}
        .time=${this.time}
        .primaryActionLabel=${this.primaryActionLabel}
        .size=${this.size}
        .open=${this.open}
        .hasSecondaryIcon=${this.hasIcon}
        .isShelved=${this.shelved}
        .hasTrailingIcon=${this.hasTrailingIcon}
        enhancedIcon
        hasPrimaryIcon
        @message-click=${this.handleMessageClick}
        @primary-action-click=${this.handleActionClick}
      >
        <slot name="alert-icon" slot="primary-icon"></slot>
        <slot name="title" slot="title">${this.title}</slot>
        <slot name="description" slot="description">${this.description}</slot>
        ${this.hasIcon?s`<slot name="icon" slot="secondary-icon"></slot>`:g}
        ${Jo(this.status,[["no-ack-alarm",()=>s`<obi-alarm-noack-iec
                slot="trailing-icon"
                useCssColor
              ></obi-alarm-noack-iec>`],["no-ack-warning",()=>s`<obi-warning-noack-iec
                slot="trailing-icon"
                useCssColor
              ></obi-warning-noack-iec>`]])}
      </obc-message-menu-item>
    `}};j.styles=x(Xo);K([n({type:Boolean})],j.prototype,"hasIcon",2);K([n({type:Boolean,reflect:!0})],j.prototype,"shelved",2);K([n({type:String})],j.prototype,"title",2);K([n({type:String})],j.prototype,"description",2);K([n({type:String})],j.prototype,"day",2);K([n({type:String})],j.prototype,"time",2);K([n({type:String,reflect:!0})],j.prototype,"status",2);K([n({type:Boolean})],j.prototype,"open",2);K([n({type:String})],j.prototype,"size",2);K([n({type:Boolean})],j.prototype,"animateIntro",2);j=K([h("obc-alert-menu-item")],j);var mt=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

:host {
  flex: 1;
}

.wrapper {
  height: var(--ui-components-button-touch-target-size);
  width: 100%;
  min-width: var(
    --ui-components-icon-toggle-button-horizontal-item-touch-target-size
  );
  min-height: var(
    --ui-components-toggle-button-toggle-button-item-touch-target-size
  );
  user-select: none;
  padding: 0;
  background: transparent;
  display: flex;
  appearance: none;
  border: none;
  align-items: center;
  justify-content: center;
  position: relative;
}

.wrapper {
            cursor: pointer;
}

.wrapper:focus {
            outline: none;
}

.wrapper .visible-wrapper {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.wrapper.activated .visible-wrapper {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

.wrapper:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper:active .visible-wrapper {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

.wrapper:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper:disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper.disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper:disabled {
            cursor: not-allowed;
}

.wrapper.disabled {
            cursor: not-allowed;
}

.wrapper.activated .visible-wrapper {
      background-color: var(--flat-pressed-background-color);
      border-color: var(--flat-pressed-border-color);
    }

.wrapper.type-flat {
    border: none;
  }

.wrapper.hug-text:not(.icon-text-under) .visible-wrapper {
    width: fit-content;
  }

.wrapper.large:not(.icon-text-under) .visible-wrapper {
    height: 100%;
  }

.visible-wrapper {
  box-sizing: border-box;
  display: flex;
  height: var(--ui-components-toggle-button-toggle-button-item-visual-size);
  min-width: var(
    --ui-components-toggle-button-icon-toggle-button-horizontal-item-touch-target-size
  );
  padding: 0px calc(var(--ui-components-check-button-padding-horizontal) * 2);
  border-radius: var(
    --ui-components-toggle-button-toggle-button-item-border-radius
  );
  width: 100%;
  position: relative;
  align-items: center;
  justify-content: center;
}

.icon {
  color: var(--on-flat-neutral-color);
  width: var(--ui-components-toggle-button-toggle-button-item-icon-size);
  height: var(--ui-components-toggle-button-toggle-button-item-icon-size);
}

.label {
  text-wrap: nowrap;
}

.label-container {
  display: flex;
  align-items: center;
  justify-content: center;
  width: 100%;
}

.wrapper.inline-label .label {
  font-family: var(--font-family-main);
  font-weight: var(--global-typography-ui-body-font-weight);
  font-size: var(--global-typography-ui-body-font-size);
  line-height: var(--global-typography-ui-body-line-height);
  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
  color: var(--on-flat-active-color);
  padding: 0px
    var(--ui-components-toggle-button-toggle-button-item-label-spacing, 8px);
}

:is(.wrapper.selected.type-regular .visible-wrapper) {
            border-color: var(--selected-enabled-border-color);
            background-color: var(--selected-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--selected-enabled-border-color);
            --base-background-color: var(--selected-enabled-background-color);
}

:is(.wrapper.selected.type-regular .visible-wrapper):focus {
            outline: none;
}

.activated:is(.wrapper.selected.type-regular .visible-wrapper) {
            border-color: var(--selected-activated-border-color);
            background-color: var(--selected-activated-background-color);
            --base-border-color: var(--selected-activated-border-color);
            --base-background-color: var(--selected-activated-background-color);
}

@media (hover:hover) {

:is(.wrapper.selected.type-regular .visible-wrapper):hover {
                        border-color: color-mix(in srgb, var(--selected-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--selected-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.wrapper.selected.type-regular .visible-wrapper):active {
            border-color: var(--selected-pressed-border-color);
            background-color: var(--selected-pressed-background-color);
}

:is(.wrapper.selected.type-regular .visible-wrapper):focus-visible {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.wrapper.selected.type-regular .visible-wrapper):disabled {
            border-color: var(--selected-disabled-border-color);
            background-color: var(--selected-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-selected-disabled-color) !important;
}

.disabled:is(.wrapper.selected.type-regular .visible-wrapper) {
            border-color: var(--selected-disabled-border-color);
            background-color: var(--selected-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-selected-disabled-color) !important;
}

.wrapper.selected.type-regular .icon {
    color: var(--on-selected-active-color);
  }

.wrapper.selected.type-regular .label {
    font-family: var(--font-family-main);
    font-weight: var(--global-typography-ui-label-active-font-weight);
    font-size: var(--global-typography-ui-label-active-font-size);
    line-height: var(--global-typography-ui-label-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
  }

.wrapper.selected.type-regular.inline-label .label {
    font-family: var(--font-family-main);
    font-weight: var(--font-weight-bold);
    font-size: var(--global-typography-ui-body-active-font-size);
    line-height: var(--global-typography-ui-body-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--on-selected-active-color);
  }

.wrapper.selected.type-regular.disabled .visible-wrapper {
      border-color: var(--selected-disabled-border-color);
      background-color: var(--selected-disabled-background-color);
      cursor: not-allowed;
    }

.wrapper.selected.type-regular.disabled .icon,.wrapper.selected.type-regular.disabled.inline-label .label {
      color: var(--on-selected-disabled-color);
    }

.wrapper.selected.type-regular.disabled .label {
      color: var(--on-flat-disabled-color);
    }

:is(.wrapper.selected.type-flat .visible-wrapper) {
            border-color: var(--amplified-enabled-border-color);
            background-color: var(--amplified-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--amplified-enabled-border-color);
            --base-background-color: var(--amplified-enabled-background-color);
}

:is(.wrapper.selected.type-flat .visible-wrapper):focus {
            outline: none;
}

.activated:is(.wrapper.selected.type-flat .visible-wrapper) {
            border-color: var(--amplified-activated-border-color);
            background-color: var(--amplified-activated-background-color);
            --base-border-color: var(--amplified-activated-border-color);
            --base-background-color: var(--amplified-activated-background-color);
}

@media (hover:hover) {

:is(.wrapper.selected.type-flat .visible-wrapper):hover {
                        border-color: color-mix(in srgb, var(--amplified-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--amplified-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.wrapper.selected.type-flat .visible-wrapper):active {
            border-color: var(--amplified-pressed-border-color);
            background-color: var(--amplified-pressed-background-color);
}

:is(.wrapper.selected.type-flat .visible-wrapper):focus-visible {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.wrapper.selected.type-flat .visible-wrapper):disabled {
            border-color: var(--amplified-disabled-border-color);
            background-color: var(--amplified-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-amplified-disabled-color) !important;
}

.disabled:is(.wrapper.selected.type-flat .visible-wrapper) {
            border-color: var(--amplified-disabled-border-color);
            background-color: var(--amplified-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-amplified-disabled-color) !important;
}

.wrapper.selected.type-flat .icon {
    color: var(--on-amplified-active-color);
  }

.wrapper.selected.type-flat .label {
    font-family: var(--font-family-main);
    font-weight: var(--global-typography-ui-label-active-font-weight);
    font-size: var(--global-typography-ui-label-active-font-size);
    line-height: var(--global-typography-ui-label-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--on-amplified-active-color);
  }

.wrapper.selected.type-flat.inline-label .label {
    font-family: var(--font-family-main);
    font-weight: var(--font-weight-bold);
    font-size: var(--global-typography-ui-body-active-font-size);
    line-height: var(--global-typography-ui-body-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--on-amplified-active-color);
  }

.wrapper.selected.type-flat.disabled .visible-wrapper {
      border-color: var(--amplified-disabled-border-color);
      background-color: var(--amplified-disabled-background-color);
      cursor: not-allowed;
    }

.wrapper.selected.type-flat.disabled .icon,.wrapper.selected.type-flat.disabled .label,.wrapper.selected.type-flat.disabled.inline-label .label {
      color: var(--on-amplified-disabled-color);
    }

:is(.wrapper.selected.type-normal .visible-wrapper) {
            border-color: var(--normal-enabled-border-color);
            background-color: var(--normal-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--normal-enabled-border-color);
            --base-background-color: var(--normal-enabled-background-color);
}

:is(.wrapper.selected.type-normal .visible-wrapper):focus {
            outline: none;
}

.activated:is(.wrapper.selected.type-normal .visible-wrapper) {
            border-color: var(--normal-activated-border-color);
            background-color: var(--normal-activated-background-color);
            --base-border-color: var(--normal-activated-border-color);
            --base-background-color: var(--normal-activated-background-color);
}

@media (hover:hover) {

:is(.wrapper.selected.type-normal .visible-wrapper):hover {
                        border-color: color-mix(in srgb, var(--normal-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--normal-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

:is(.wrapper.selected.type-normal .visible-wrapper):active {
            border-color: var(--normal-pressed-border-color);
            background-color: var(--normal-pressed-background-color);
}

:is(.wrapper.selected.type-normal .visible-wrapper):focus-visible {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

:is(.wrapper.selected.type-normal .visible-wrapper):disabled {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.disabled:is(.wrapper.selected.type-normal .visible-wrapper) {
            border-color: var(--normal-disabled-border-color);
            background-color: var(--normal-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-normal-disabled-color) !important;
}

.wrapper.selected.type-normal .icon {
    color: var(--on-normal-neutral-color);
  }

.wrapper.selected.type-normal .label {
    font-family: var(--font-family-main);
    font-weight: var(--global-typography-ui-label-active-font-weight);
    font-size: var(--global-typography-ui-label-active-font-size);
    line-height: var(--global-typography-ui-label-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--on-normal-active-color);
  }

.wrapper.selected.type-normal.inline-label .label {
    font-family: var(--font-family-main);
    font-weight: var(--font-weight-bold);
    font-size: var(--global-typography-ui-body-active-font-size);
    line-height: var(--global-typography-ui-body-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--on-normal-active-color);
  }

.wrapper.selected.type-normal.disabled .visible-wrapper {
      border-color: var(--normal-disabled-border-color);
      background-color: var(--normal-disabled-background-color);
      cursor: not-allowed;
    }

.wrapper.selected.type-normal.disabled .icon,.wrapper.selected.type-normal.disabled .label,.wrapper.selected.type-normal.disabled.inline-label .label {
      color: var(--on-normal-disabled-color);
    }

.wrapper.selected.icon-text-under .label {
  color: var(--element-active-color);
  font-family: var(--font-family-main);
  font-weight: var(--global-typography-ui-label-active-font-weight);
  font-size: var(--global-typography-ui-label-active-font-size);
  line-height: var(--global-typography-ui-label-active-line-height);
  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.wrapper.icon-text-under {
  align-items: flex-start;
  justify-content: flex-start;
  flex-direction: column;
  padding-top: 0;
  height: auto;
  min-height: var(--ui-components-button-touch-target-size);
}

.wrapper.icon-text-under .visible-wrapper {
  margin-top: 0;
  height: var(--ui-components-toggle-button-toggle-button-item-visual-size);
}

.wrapper.icon-text-under .label-container {
  display: flex;
  align-items: center;
  justify-content: center;
  width: 100%;
}

.wrapper.icon-text-under .label {
  color: var(--element-active-color, #1a1a1a);
  text-align: center;
  font-family: var(--font-family-main);
  font-weight: var(--font-weight-regular);
  font-size: var(--global-typography-ui-label-font-size);
  line-height: var(--global-typography-ui-label-line-height);
  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.wrapper.disabled {
  cursor: not-allowed;
}

.wrapper.disabled .visible-wrapper {
    cursor: not-allowed;
  }

.wrapper.disabled .icon,.wrapper.disabled .label,.wrapper.disabled.inline-label .label,.wrapper.disabled.icon-text-under .label {
    color: var(--on-flat-disabled-color);
  }
`;var wi=Object.defineProperty,yi=Object.getOwnPropertyDescriptor,ee=(a,e,t,o)=>{for(var r=o>1?void 0:o?yi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&wi(e,t,r),r},xr=(a=>(a.icon="icon",a.text="text",a.iconTextUnder="icon-text-under",a.iconText="text-icon",a))(xr||{}),Pe=(a=>(a.flat="flat",a.regular="regular",a.normal="normal",a))(Pe||{}),F=class extends d{constructor(){super(...arguments),this.value="value",this.selected=!1,this.activated=!1,this.type="text",this.variant="regular",this.hugText=!1,this.showDivider=!0,this.disabled=!1,this.large=!1}onClick(a){if(this.disabled){a.preventDefault();return}this.selected||this.dispatchEvent(new CustomEvent("selected",{detail:{value:this.value}}))}render(){let a=this.type==="text"||this.type==="text-icon",e=this.type!=="text",t=this.type!=="icon",o=this.type==="icon-text-under";return s`
      <button
        class=${$({wrapper:!0,selected:this.selected,"inline-label":a,"type-flat":this.variant==="flat","type-regular":this.variant==="regular","type-normal":this.variant==="normal","icon-text-under":o,"hug-text":this.hugText,disabled:this.disabled,activated:this.activated,large:this.large})}
        ?disabled=${this.disabled}
        @click=${this.onClick}
      >
        <div class="visible-wrapper" part="visible-wrapper">
          ${e?s`<div class="icon" part="icon">
                <slot name="icon"></slot>
              </div>`:""}
          ${t&&!o?s`<div class="label"><slot></slot></div>`:""}
        </div>
        ${t&&o?s`<div class="label-container">
              <div class="label"><slot></slot></div>
            </div>`:""}
      </button>
    `}};F.styles=x(mt);ee([n({type:String})],F.prototype,"value",2);ee([n({type:Boolean,reflect:!0})],F.prototype,"selected",2);ee([n({type:Boolean,reflect:!0})],F.prototype,"activated",2);ee([n({type:String})],F.prototype,"type",2);ee([n({type:String})],F.prototype,"variant",2);ee([n({type:Boolean})],F.prototype,"hugText",2);ee([n({type:Boolean,reflect:!0})],F.prototype,"showDivider",2);ee([n({type:Boolean,reflect:!0})],F.prototype,"disabled",2);ee([n({type:Boolean,reflect:!0})],F.prototype,"large",2);F=ee([h("obc-toggle-button-option")],F);var ft=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

:host {
  isolation: isolate;
}

.outer-wrapper {
  box-sizing: border-box;
  width: 100%;
  display: flex;
  align-items: center;
  min-height: var(--ui-components-toggle-button-touch-target-size);
}

.outer-wrapper.hug-text {
    width: fit-content;
  }

.outer-wrapper.icon-text-under .wrapper {
    height: var(--ui-components-toggle-button-toggle-button-item-visual-size);
    align-items: flex-start;
  }

.outer-wrapper.disabled .wrapper {
    background-color: var(--indent-disabled-background-color);
    border-color: var(--indent-disabled-border-color);
  }

.outer-wrapper.large:not(.icon-text-under) .wrapper {
    height: 100%;
  }

.wrapper {
  box-sizing: border-box;
  display: flex;
  position: relative;
  align-items: center;
  height: var(--ui-components-toggle-button-toggle-button-item-visual-size);
  outline: 1px solid var(--indent-enabled-border-color);
  outline-offset: -1px;
  width: 100%;
  background: var(--indent-enabled-background-color);
  flex-shrink: 0;
  border-radius: var(--ui-components-toggle-button-border-radius);
}

.outer-wrapper.flat .wrapper {
  background: none;
  outline: none;
  border: none;
}

.outer-wrapper ::slotted(*:not(:first-child):not([selected]))::before {
    box-sizing: border-box;
    content: "";
    position: absolute;
    top: 0;
    bottom: 0;
    margin-left: -0.5px;
    margin-top: auto;
    margin-bottom: auto;
    z-index: -1;
    display: block;
    width: 1px;
    border-radius: 1px;
    background: var(--border-divider-color);
    height: var(--ui-components-divider-height-small);
    fill: var(--border-divider-color);
  }

.outer-wrapper.icon-text-under {
  padding: 0;
  align-items: flex-start;
}

::slotted(:not([showdivider]))::before {
  content: none !important;
}

.wrapper ::slotted(*) {
  flex: 1;
}
`;var Ci=Object.defineProperty,xi=Object.getOwnPropertyDescriptor,re=(a,e,t,o)=>{for(var r=o>1?void 0:o?xi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Ci(e,t,r),r},W=class extends d{constructor(){super(...arguments),this.value="",this.type=xr.text,this.variant=Pe.regular,this.hugText=!1,this.externalControl=!1,this.disabled=!1,this.large=!1,this._originalDisabledStates=new Map}hasAnyEnabledOption(){return this.disabled?!1:Array.from(this.options).some(a=>!a.disabled)}canSelectOption(a){if(this.disabled)return!1;let e=this.getOptionByValue(a);return e!==null&&!e.disabled}getOptionByValue(a){return Array.from(this.options).find(e=>e.value===a)||null}getFirstSelectableOption(){return this.disabled?null:Array.from(this.options).find(a=>!a.disabled)||null}updateSelection(a,e=!0){let t=this.value;if(!this.hasAnyEnabledOption()){this.options.forEach(o=>{o.selected=o.value===this.value}),this.setNoDivider();return}if(!this.canSelectOption(a)){if(this.value&&this.getOptionByValue(this.value)){this.options.forEach(r=>{r.selected=r.value===this.value}),this.setNoDivider();return}a=this.getFirstSelectableOption()?.value||""}this.value=a,this.options.forEach(o=>{o.selected=o.value===a}),this.setNoDivider(),e&&t!==a&&this.dispatchEvent(new CustomEvent("value",{detail:{value:a,previousValue:t}}))}updateActivated(a){a?this.options.forEach(e=>{e.activated=e.value===a}):this.options.forEach(e=>{e.activated=!1})}setNoDivider(){let a=Array.from(this.options).findIndex(t=>t.selected);if(this.options.forEach(t=>{t.showDivider=!0}),a===-1)return;let e=this.options[a+1];e&&(e.showDivider=!1)}firstUpdated(a){super.firstUpdated(a);let e=Array.from(this.options).map(o=>o.value),t=new Set(e);if(e.length!==t.size&&console.warn("Toggle button group has duplicate values. This may cause unexpected behavior."),this.options.forEach(o=>{this._originalDisabledStates.set(o,o.hasAttribute("disabled")),o.addEventListener("selected",i=>this.handleOptionClick(i)),new MutationObserver(i=>{i.forEach(l=>{l.attributeName==="disabled"&&!o.hasAttribute("data-group-disabled")&&(this._originalDisabledStates.set(o,o.hasAttribute("disabled")),this.handleOptionDisabledChange())})}).observe(o,{attributes:!0,attributeFilter:["disabled"]}),o.type=this.type,o.variant=this.variant,o.hugText=this.hugText,o.large=this.large,this.disabled&&(o.setAttribute("data-group-disabled","true"),o.disabled=!0)}),!this.value||!this.getOptionByValue(this.value)){let o=this.getFirstSelectableOption();o&&this.updateSelection(o.value,!1)}else this.updateSelection(this.value,!1);this.activated&&this.updateActivated(this.activated)}handleOptionDisabledChange(){if(this.getOptionByValue(this.value)?.disabled&&this.hasAnyEnabledOption()){let e=this.getFirstSelectableOption();e&&this.updateSelection(e.value)}}handleOptionClick(a){let{value:e}=a.detail;this.externalControl?this.dispatchEvent(new CustomEvent("value",{detail:{value:e,previousValue:this.value}})):this.updateSelection(e)}willUpdate(a){a.has("value")&&this.updateSelection(this.value),a.has("activated")&&this.updateActivated(this.activated),(a.has("type")||a.has("variant")||a.has("hugText")||a.has("large"))&&this.options.forEach(e=>{e.type=this.type,e.variant=this.variant,e.hugText=this.hugText,e.large=this.large}),a.has("disabled")&&this.options.forEach(e=>{if(this.disabled)e.setAttribute("data-group-disabled","true"),e.disabled=!0;else{e.removeAttribute("data-group-disabled");let t=this._originalDisabledStates.get(e)||!1;e.disabled=t}})}updated(a){if(super.updated(a),this.getOptionByValue(this.value)?.disabled&&this.hasAnyEnabledOption()){let t=this.getFirstSelectableOption();t&&this.updateSelection(t.value)}}render(){let a={"outer-wrapper":!0,flat:this.variant===Pe.flat,regular:this.variant===Pe.regular,"hug-text":this.hugText,"icon-text-under":this.type===xr.iconTextUnder,disabled:this.disabled,large:this.large};return s`
      <div class=${$(a)}>
        <div class="wrapper">
          <slot></slot>
        </div>
      </div>
    `}};W.styles=x(ft);re([n({type:String})],W.prototype,"value",2);re([n({type:String})],W.prototype,"activated",2);re([n({type:String})],W.prototype,"type",2);re([n({type:String})],W.prototype,"variant",2);re([n({type:Boolean})],W.prototype,"hugText",2);re([n({type:Boolean})],W.prototype,"externalControl",2);re([n({type:Boolean,reflect:!0})],W.prototype,"disabled",2);re([n({type:Boolean,reflect:!0})],W.prototype,"large",2);re([wo({selector:"obc-toggle-button-option"})],W.prototype,"options",2);W=re([h("obc-toggle-button-group")],W);var wt=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

* {
  box-sizing: border-box;
}

:host {
  display: block;
  width: fit-content;
}

.wrapper {
  display: flex;
  flex-direction: column;
  width: fit-content;
  padding: var(--instrument-components-readout-padding-vertical)
    var(--instrument-components-readout-padding-horizontal);
}

.wrapper.horizontal {
    flex-direction: row;
    align-items: center;
  }

.wrapper .setpoint,.wrapper .value,.wrapper .label,.wrapper .src {
    display: flex;
    flex-direction: row;
    justify-content: space-between;
    align-items: center;
    padding: 0px var(--instrument-components-readout-padding-horizontal);
  }

.wrapper .setpoint {
    color: var(--instrument-enhanced-secondary-color);
    font-family: var(--global-typography-font-family);
    font-weight: var(
    --global-typography-instrument-value-regular-font-weight-regular
  );
    font-size: var(--global-typography-instrument-value-regular-font-size);
    line-height: var(--global-typography-instrument-value-regular-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    transition: opacity 10ms ease-in-out;
  }

.wrapper.hide-setpoint .setpoint {
      opacity: 0;
      transition: opacity 0.2s ease-in-out;
    }

.wrapper.horizontal.enhanced .setpoint {
    font-family: var(--global-typography-font-family);
    font-weight: var(
    --global-typography-instrument-value-large-font-weight-regular
  );
    font-size: var(--global-typography-instrument-value-large-font-size);
    line-height: var(--global-typography-instrument-value-large-line-height);
    letter-spacing: var(
    --global-typography-instrument-value-large-letter-spacing
  );
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
  }

.wrapper .value {
    font-family: var(--global-typography-font-family);
    font-weight: var(
    --global-typography-instrument-value-regular-font-weight-active
  );
    font-size: var(--global-typography-instrument-value-regular-font-size);
    line-height: var(--global-typography-instrument-value-regular-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    padding: 0px var(--instrument-components-readout-padding-horizontal);
    justify-content: end;
  }

:is(.wrapper .value) .value-hint-zero {
      opacity: 0;
      color: var(--border-outline-color);
    }

:is(.wrapper .value) .value-blue {
      color: var(--instrument-enhanced-secondary-color);
    }

.wrapper.show-zero-padding .value-hint-zero {
      opacity: 1;
    }

.wrapper .label {
    justify-content: end;
    gap: var(--instrument-components-readout-icon-spacing);
    color: var(--element-neutral-color);
    text-wrap: nowrap;
  }

:is(.wrapper .label) .tag {
      font-family: var(--global-typography-font-family);
      font-weight: var(--global-typography-instrument-label-font-weight);
      font-size: var(--global-typography-instrument-label-font-size);
      line-height: var(--global-typography-instrument-label-line-height);
      font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
      width: var(--obc-instrument-field-tag-width);
    }

:is(.wrapper .label) .unit {
      font-family: var(--global-typography-font-family);
      font-weight: var(--global-typography-instrument-unit-font-weight);
      font-size: var(--global-typography-instrument-unit-font-size);
      line-height: var(--global-typography-instrument-unit-line-height);
      font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    }

.wrapper.off .label {
    color: var(--element-inactive-color);
  }

.wrapper.horizontal.enhanced {
    height: 48px;
  }

.wrapper.horizontal.enhanced .label {
      flex-direction: column;
      align-items: start;
      justify-content: center;
      gap: 0;
    }

.wrapper.horizontal .label {
      align-items: start;
    }

.wrapper .src {
    font-family: var(--global-typography-font-family);
    font-weight: var(--global-typography-instrument-unit-font-weight);
    font-size: var(--global-typography-instrument-unit-font-size);
    line-height: var(--global-typography-instrument-unit-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--element-neutral-color);
    justify-content: end;
    width: var(--obc-instrument-field-source-width);
    box-sizing: content-box;
  }

.wrapper.off .src {
    color: var(--element-inactive-color);
  }

.wrapper.horizontal .src {
    justify-content: start;
  }

.wrapper.horizontal.enhanced .src {
    font-family: var(--font-family-main);
    font-weight: var(--global-typography-ui-body-font-weight);
    font-size: var(--global-typography-ui-body-font-size);
    line-height: var(--global-typography-ui-body-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
  }

.wrapper.neutral-color .value-blue {
      color: var(--element-neutral-color);
    }

.wrapper.off .value-blue {
      color: var(--element-inactive-color);
    }

.wrapper.enhanced .value {
      font-family: var(--global-typography-font-family);
      font-weight: var(
    --global-typography-instrument-value-large-font-weight-active
  );
      font-size: var(--global-typography-instrument-value-large-font-size);
      line-height: var(--global-typography-instrument-value-large-line-height);
      letter-spacing: var(
    --global-typography-instrument-value-large-letter-spacing
  );
      font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    }

.wrapper .divider {
    height: var(--instrument-components-readout-divider-height-regular);
    width: 1px;
    background-color: var(--border-outline-color);
    border-radius: 1px;
    margin: 0
      calc(var(--instrument-components-readout-padding-horizontal) - 0.5px);
  }

.wrapper.regular .divider {
    height: var(--instrument-components-readout-divider-height-small);
  }

.wrapper:has(.src-picker) .src-divider {
    margin-right: 0;
  }

.wrapper .src:has(.src-picker) {
    padding-left: 0;
  }

.wrapper .src-picker {
    anchor-name: --src-picker;
  }

.wrapper .src-picker::part(visible-wrapper) {
    padding: 0;
    padding-left: calc(
      var(--instrument-components-readout-padding-horizontal) - 0.5px +
        var(--instrument-components-readout-icon-spacing)
    );
    border: 0;
  }

.wrapper .src-picker::part(label) {
    padding: 0;
    font-family: var(--font-family-main);
    font-weight: var(--global-typography-ui-body-font-weight);
    font-size: var(--global-typography-ui-body-font-size);
    line-height: var(--global-typography-ui-body-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
    color: var(--element-neutral-color);
  }

.wrapper.center .label {
  justify-content: center;
}

.src-picker-content {
  position: absolute;
  position-anchor: --src-picker;
  top: calc(anchor(bottom) - 8px);
  left: anchor(left);
}
`;var ki=Object.defineProperty,Li=Object.getOwnPropertyDescriptor,yt=(a,e,t,o)=>{for(var r=o>1?void 0:o?Li(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&ki(e,t,r),r},kr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M8.9313 10C8.32548 10 8.02257 10 7.88231 10.1198C7.76061 10.2237 7.69602 10.3797 7.70858 10.5392C7.72305 10.7231 7.93724 10.9373 8.36561 11.3657L11.4342 14.4343C11.6323 14.6323 11.7313 14.7313 11.8454 14.7684C11.9458 14.8011 12.054 14.8011 12.1544 14.7684C12.2686 14.7313 12.3676 14.6323 12.5656 14.4343L15.6342 11.3657C16.0626 10.9373 16.2768 10.7231 16.2913 10.5392C16.3038 10.3797 16.2392 10.2237 16.1175 10.1198C15.9773 10 15.6744 10 15.0686 10H8.9313Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M8.9313 10C8.32548 10 8.02257 10 7.88231 10.1198C7.76061 10.2237 7.69602 10.3797 7.70858 10.5392C7.72305 10.7231 7.93724 10.9373 8.36561 11.3657L11.4342 14.4343C11.6323 14.6323 11.7313 14.7313 11.8454 14.7684C11.9458 14.8011 12.054 14.8011 12.1544 14.7684C12.2686 14.7313 12.3676 14.6323 12.5656 14.4343L15.6342 11.3657C16.0626 10.9373 16.2768 10.7231 16.2913 10.5392C16.3038 10.3797 16.2392 10.2237 16.1175 10.1198C15.9773 10 15.6744 10 15.0686 10H8.9313Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};kr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;yt([n({type:Boolean})],kr.prototype,"useCssColor",2);kr=yt([h("obi-drop-down-google")],kr);var Ct=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

* {
  box-sizing: border-box;
}

.wrapper {
  display: flex;
  align-items: center;
  width: 100%;
  height: var(--menu-navigation-components-navigation-item-touch-target-size);
  transition: height 200ms;
  text-decoration: none;
  user-select: none;
}

.wrapper:focus-visible {
    outline-offset: -2px;
  }

.wrapper {
            cursor: pointer;
}

.wrapper:focus {
            outline: none;
}

.wrapper .visible-wrapper {
            border-color: var(--flat-enabled-border-color);
            background-color: var(--flat-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--flat-enabled-border-color);
            --base-background-color: var(--flat-enabled-background-color);
}

.wrapper.activated .visible-wrapper {
            border-color: var(--flat-activated-border-color);
            background-color: var(--flat-activated-background-color);
            --base-border-color: var(--flat-activated-border-color);
            --base-background-color: var(--flat-activated-background-color);
}

@media (hover:hover) {

.wrapper:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--flat-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--flat-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper:active .visible-wrapper {
            border-color: var(--flat-pressed-border-color);
            background-color: var(--flat-pressed-background-color);
}

.wrapper:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper:disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper.disabled .visible-wrapper {
            border-color: var(--flat-disabled-border-color);
            background-color: var(--flat-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-flat-disabled-color) !important;
}

.wrapper:disabled {
            cursor: not-allowed;
}

.wrapper.disabled {
            cursor: not-allowed;
}

.wrapper {
  color: var(--on-flat-active-color);
}

.wrapper .visible-wrapper {
    display: flex;
    align-items: center;
    width: 100%;
    height: 100%;
    border-radius: var(
      --menu-navigation-components-navigation-item-border-radius
    );
    padding: 0px
      calc(
        var(
            --menu-navigation-components-navigation-item-margin-horizontal-list-item
          ) +
          var(--menu-navigation-components-navigation-item-padding-horizontal)
      );
  }

.wrapper {

  font-family: var(--font-family-main);

  font-weight: var(--global-typography-ui-body-font-weight);

  font-size: var(--global-typography-ui-body-font-size);

  line-height: var(--global-typography-ui-body-line-height);

  font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.wrapper.full .flyout-wrapper {
    display: flex;
    width: var(
      --menu-navigation-components-navigation-item-flyout-icon-container-size
    );
    align-items: center;
  }

:is(.wrapper.full .flyout-wrapper) .icon {
      flex-shrink: 0;
    }

.wrapper.icon-only,.wrapper.icon-only-large {
    width: var(--menu-navigation-components-navigation-item-touch-target-size);
    padding: var(
        --menu-navigation-components-navigation-item-margin-vertical-icon-button
      )
      var(
        --menu-navigation-components-navigation-item-margin-horizontal-icon-button
      );
  }

:is(.wrapper.icon-only,.wrapper.icon-only-large) .visible-wrapper {
      position: relative;
      padding: 0;
      display: flex;
      align-items: center;
      justify-content: center;
    }

.wrapper.icon-only-large {
    width: var(--menu-navigation-components-navigation-item-touch-target-size);
    height: var(--menu-navigation-components-navigation-item-touch-target-size);
    padding: 0;
  }

.wrapper.icon-only-large .icon.leading {
      anchor-name: --leading-icon;
    }

.wrapper.icon-only-large .icon.trailing {
      width: var(--menu-navigation-components-navigation-item-icon-size);
      height: var(--menu-navigation-components-navigation-item-icon-size);
      flex-shrink: 0;
      position: absolute;
      right: anchor(right);
      transform: translateX(60%);
      position-anchor: --leading-icon;
      top: anchor(top);
      bottom: anchor(bottom);
      margin: auto;
    }

.wrapper.compact {
    position: relative;
    width: var(
      --menu-navigation-components-navigation-item-touch-target-size-large
    );
    height: var(
      --menu-navigation-components-navigation-item-touch-target-size-large
    );
    padding: var(
        --menu-navigation-components-navigation-item-margin-vertical-icon-button
      )
      var(
        --menu-navigation-components-navigation-item-margin-horizontal-icon-button
      );
  }

.wrapper.compact .visible-wrapper {
      padding: 0;
      display: flex;
      flex-direction: column;
      align-items: center;
      justify-content: center;
    }

.wrapper.compact .icon.leading {
      anchor-name: --leading-icon;
    }

.wrapper.compact .icon.trailing {
      width: var(--menu-navigation-components-navigation-item-icon-size);
      height: var(--menu-navigation-components-navigation-item-icon-size);
      flex-shrink: 0;
      position: absolute;
      right: anchor(right);
      transform: translateX(60%);
      position-anchor: --leading-icon;
      top: anchor(top);
      bottom: anchor(bottom);
      margin: auto;
    }

.wrapper.compact .label {
      font-family: var(--font-family-main);
      font-weight: var(--font-weight-regular);
      font-size: var(--global-typography-ui-label-font-size);
      line-height: var(--global-typography-ui-label-line-height);
      font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
      flex-grow: 0;
      flex-basis: auto;
    }

.checked :is(.wrapper.compact .label) {
        font-family: var(--font-family-main);
        font-weight: var(--global-typography-ui-label-active-font-weight);
        font-size: var(--global-typography-ui-label-active-font-size);
        line-height: var(--global-typography-ui-label-active-line-height);
        font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
      }

.wrapper.checked {
            cursor: pointer;
}

.wrapper.checked:focus {
            outline: none;
}

.wrapper.checked .visible-wrapper {
            border-color: var(--amplified-enabled-border-color);
            background-color: var(--amplified-enabled-background-color);
            border-width: 1px;
            border-style: solid;
            cursor: pointer;
            --base-border-color: var(--amplified-enabled-border-color);
            --base-background-color: var(--amplified-enabled-background-color);
}

.wrapper.checked.activated .visible-wrapper {
            border-color: var(--amplified-activated-border-color);
            background-color: var(--amplified-activated-background-color);
            --base-border-color: var(--amplified-activated-border-color);
            --base-background-color: var(--amplified-activated-background-color);
}

@media (hover:hover) {

.wrapper.checked:hover .visible-wrapper {
                        border-color: color-mix(in srgb, var(--amplified-hover-border-color) calc(var(--obc-can-hover) * 100%), var(--base-border-color));
                        background-color: color-mix(in srgb, var(--amplified-hover-background-color) calc(var(--obc-can-hover) * 100%), var(--base-background-color));
            }
}

.wrapper.checked:active .visible-wrapper {
            border-color: var(--amplified-pressed-border-color);
            background-color: var(--amplified-pressed-background-color);
}

.wrapper.checked:focus-visible .visible-wrapper {
            outline-color: var(--border-focus-color);
            outline-width: var(--global-size-spacing-border-weight-focusframe);
            outline-style: solid;
            border-color: var(--container-global-color);
            z-index: 1;
}

.wrapper.checked:disabled .visible-wrapper {
            border-color: var(--amplified-disabled-border-color);
            background-color: var(--amplified-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-amplified-disabled-color) !important;
}

.wrapper.checked.disabled .visible-wrapper {
            border-color: var(--amplified-disabled-border-color);
            background-color: var(--amplified-disabled-background-color);
            cursor: not-allowed;
            color: var(--on-amplified-disabled-color) !important;
}

.wrapper.checked:disabled {
            cursor: not-allowed;
}

.wrapper.checked.disabled {
            cursor: not-allowed;
}

.wrapper.checked {
    font-family: var(--font-family-main);
    font-weight: var(--font-weight-bold);
    font-size: var(--global-typography-ui-body-active-font-size);
    line-height: var(--global-typography-ui-body-active-line-height);
    font-feature-settings:
    "liga" off,
    "clig" off,
    "ss04" on;
}

.wrapper.checked .icon.leading {
      color: var(--instrument-enhanced-secondary-color);
    }

.wrapper.group-selected .visible-wrapper {
    background: var(--flat-pressed-background-color);
    border-color: var(--flat-hover-border-color);
  }

.wrapper .icon {
    display: flex;
    align-items: center;
    color: var(--on-flat-neutral-color);
  }

.wrapper.full.has-icon .icon.leading {
    margin-right: var(
      --menu-navigation-components-navigation-item-label-spacing
    );
  }

.wrapper ::slotted([slot="icon"]),.wrapper ::slotted([slot="trailing-icon"]) {
    display: block;
    width: var(--menu-navigation-components-navigation-item-icon-size);
    height: var(--menu-navigation-components-navigation-item-icon-size);
  }

.wrapper .icon.trailing {
    width: var(--menu-navigation-components-navigation-item-icon-size);
    height: var(--menu-navigation-components-navigation-item-icon-size);
  }

.wrapper .label {
    flex: 1;
    overflow: hidden;
    text-overflow: ellipsis;
    white-space: nowrap;
    min-width: 0;
  }
`;var _i=Object.defineProperty,$i=Object.getOwnPropertyDescriptor,xt=(a,e,t,o)=>{for(var r=o>1?void 0:o?$i(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&_i(e,t,r),r},Lr=class extends d{constructor(){super(...arguments),this.useCssColor=!1,this.icon=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="currentColor" xmlns="http://www.w3.org/2000/svg">
<path d="M9.5 15.0687C9.5 15.6745 9.5 15.9774 9.6198 16.1177C9.72374 16.2394 9.87967 16.304 10.0392 16.2914C10.2231 16.2769 10.4373 16.0627 10.8657 15.6344L13.9343 12.5657C14.1323 12.3677 14.2313 12.2687 14.2684 12.1546C14.3011 12.0541 14.3011 11.946 14.2684 11.8455C14.2313 11.7314 14.1323 11.6324 13.9343 11.4344L10.8657 8.36573C10.4373 7.93736 10.2231 7.72317 10.0392 7.7087C9.87967 7.69614 9.72374 7.76073 9.6198 7.88243C9.5 8.0227 9.5 8.3256 9.5 8.93142L9.5 15.0687Z" fill="currentColor"/>
</svg>
`,this.iconCss=c`<svg width="24" height="24" viewBox="0 0 24 24" fill="none" xmlns="http://www.w3.org/2000/svg">
<path d="M9.5 15.0687C9.5 15.6745 9.5 15.9774 9.6198 16.1177C9.72374 16.2394 9.87967 16.304 10.0392 16.2914C10.2231 16.2769 10.4373 16.0627 10.8657 15.6344L13.9343 12.5657C14.1323 12.3677 14.2313 12.2687 14.2684 12.1546C14.3011 12.0541 14.3011 11.946 14.2684 11.8455C14.2313 11.7314 14.1323 11.6324 13.9343 11.4344L10.8657 8.36573C10.4373 7.93736 10.2231 7.72317 10.0392 7.7087C9.87967 7.69614 9.72374 7.76073 9.6198 7.88243C9.5 8.0227 9.5 8.3256 9.5 8.93142L9.5 15.0687Z" style="fill: var(--element-active-color)"/>
</svg>
`}render(){return s`
      <div class="wrapper">${this.useCssColor?this.iconCss:this.icon}</div>
    `}};Lr.styles=p`
    .wrapper {
      height: 100%;
      width: 100%;
      line-height: 0;
    }
    .wrapper > * {
      height: 100%;
      width: 100%;
    }
  `;xt([n({type:Boolean})],Lr.prototype,"useCssColor",2);Lr=xt([h("obi-arrow-flyout-google")],Lr);var kt=p`
          * {
            -webkit-tap-highlight-color: transparent;
          }

.wrapper {
  display: flex;
  flex-direction: column;
  justify-content: center;
  height: 100%;
  width: 320px;
  background: var(--container-global-color, #fcfcfc);
  box-shadow: var(--shadow-flat);
}

.wrapper nav {
    padding: var(--app-components-navigation-menu-margin-vertical)
      var(--app-components-navigation-menu-footer-margin-horizontal);
  }

.wrapper.icon-only,.wrapper.compact {
    width: fit-content;
  }

:is(.wrapper.icon-only,.wrapper.compact) nav.main {
      padding: var(--app-components-navigation-menu-margin-vertical) 0px;
    }

:is(.wrapper.icon-only,.wrapper.compact) .footer nav {
      padding: 0;
    }

.wrapper.icon-only-large {
    width: fit-content;
  }

.wrapper .main {
    flex: 1;
  }

.wrapper .footer {
    display: flex;
    flex-direction: column;
    border-top: 1px solid var(--border-outline-color);
    flex: 0;
  }

.wrapper.small-screen .footer nav ol {
    display: flex;
    justify-content: space-around;
    width: 100%;
  }

.full .footer.has-footer nav {
  border-bottom: 1px solid var(--border-outline-color);
}

.full .logo {
  height: 96px;
  width: 100%;
}

.icon-only-large .footer nav {
  padding-bottom: 0;
}

.icon-only-large .logo {
  padding: var(--app-components-navigation-menu-margin-vertical)
    var(--app-components-navigation-menu-footer-margin-horizontal);
  padding-top: 0;
  height: calc(
    var(--menu-navigation-components-navigation-item-touch-target-size) +
      var(--app-components-navigation-menu-margin-vertical)
  );
}

.icon-only .logo {
  height: var(--menu-navigation-components-navigation-item-touch-target-size);
}

.compact .logo {
  height: var(
    --menu-navigation-components-navigation-item-touch-target-size-large
  );
}

.logo {
  transition: height 200ms;
}

.wrapper:not(.small-screen) ::slotted([slot="logo"]) {
  width: 100%;
}

ol {
  list-style: none;
  margin: 0;
  padding: 0;
}
`;var Ei=Object.defineProperty,Si=Object.getOwnPropertyDescriptor,Ze=(a,e,t,o)=>{for(var r=o>1?void 0:o?Si(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Ei(e,t,r),r},be=(a=>(a.Full="full",a.IconOnly="icon-only",a.IconOnlyLarge="icon-only-large",a.Compact="compact",a))(be||{});var ve=class extends d{constructor(){super(...arguments),this.variant="full",this.flyoutVariant="full",this.smallScreen=!1,this.slotObservers=[],this.hasFooter=!1}findAllElements(a,e,{slot:t,stopTag:o}={}){let r=[];for(let i of a.children)if(i.tagName.toLowerCase()===e){if(t&&i.getAttribute("slot")!==t)continue;r.push(i)}else{if(o&&i.tagName.toLowerCase()===o)continue;if(t&&i.getAttribute("slot")!==t)continue;r.push(...this.findAllElements(i,e,{stopTag:o}))}return r}findAllGroups(a){return this.findAllElements(a,"obc-navigation-item-group")}findRootItems(a){return this.findAllElements(a,"obc-navigation-item",{stopTag:"obc-navigation-item-group"})}findAllItems(a,e){return this.findAllElements(a,"obc-navigation-item",{slot:e})}closeAllGroups(){this.findAllGroups(this).forEach(e=>{e.close()})}registerGroup(a){a.forEach(e=>{e.addEventListener("open",()=>{a.forEach(o=>{o!==e&&o.close()})});let t=this.findAllGroups(e);this.registerGroup(t)})}cleanupSlotObservers(){this.slotObservers.forEach(a=>a.disconnect()),this.slotObservers=[]}setupSlotObservers(){this.cleanupSlotObservers();let a=this.shadowRoot?.querySelector('slot[name="main"]'),e=this.shadowRoot?.querySelector('slot[name="footer"]');this.hasFooter=e?.assignedElements().length>0,[a,e].forEach(t=>{t&&t.assignedElements().forEach(r=>{let i=new MutationObserver(()=>{this.setupItems()});i.observe(r,{childList:!0,subtree:!0}),this.slotObservers.push(i)})})}firstUpdated(a){super.firstUpdated(a);let e=this.findAllGroups(this);this.registerGroup(e)}updated(a){super.updated(a),(a.has("variant")||a.has("flyoutVariant"))&&this.setupItems()}setVariantToFlyoutItems(a){this.findAllElements(a,"obc-navigation-item").forEach(o=>{o.variant="full"}),this.findAllGroups(a).forEach(o=>{o.variant="full",this.setVariantToFlyoutItems(o)})}disconnectedCallback(){super.disconnectedCallback(),this.cleanupSlotObservers()}handleSlotChange(){this.setupItems(),this.setupSlotObservers()}setupItems(){let a=this.variant!=="full"||this.flyoutVariant==="compact";this.setHugToGroups(this,a),this.findAllGroups(this).forEach(o=>{o.variant=this.variant,this.setVariantToFlyoutItems(o)}),this.findRootItems(this).forEach(o=>{o.variant=this.variant});let t=this.smallScreen&&this.variant==="full"?"compact":this.variant;this.findAllItems(this,"footer").forEach(o=>{o.variant=t}),this.findAllItems(this,"logo").forEach(o=>{o.variant=t}),this.findAllItems(this).forEach(o=>{o.addEventListener("click",()=>{this.closeAllGroups()})})}setHugToGroups(a,e){this.findAllGroups(a).forEach(o=>{o.hug=e,this.setHugToGroups(o,e)})}render(){return s`
      <div
        class="wrapper ${this.variant} ${this.smallScreen?"small-screen":""}"
      >
        <nav class="main">
          <ol>
            <slot name="main" @slotchange=${this.handleSlotChange}></slot>
          </ol>
        </nav>
        <div class="footer ${this.hasFooter?"has-footer":""}">
          <nav>
            <ol>
              <slot name="footer" @slotchange=${this.handleSlotChange}></slot>
              ${this.smallScreen?s` <slot name="logo"></slot> `:g}
            </ol>
          </nav>
          ${this.smallScreen?g:s`
                <div class="logo">
                  <slot name="logo"></slot>
                </div>
              `}
        </div>
      </div>
    `}};ve.styles=x(kt);Ze([n({type:String})],ve.prototype,"variant",2);Ze([n({type:String})],ve.prototype,"flyoutVariant",2);Ze([n({type:Boolean})],ve.prototype,"smallScreen",2);Ze([Fe()],ve.prototype,"hasFooter",2);ve=Ze([h("obc-navigation-menu")],ve);var Bi=Object.defineProperty,Mi=Object.getOwnPropertyDescriptor,le=(a,e,t,o)=>{for(var r=o>1?void 0:o?Mi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Bi(e,t,r),r},Y=class extends d{constructor(){super(...arguments),this.label="Label",this.checked=!1,this.variant=be.Full,this.group=!1,this.groupSelected=!1,this.hasIcon=!1,this.hasTrailingIcon=!1}onClick(){dispatchEvent(new CustomEvent("click"))}render(){let a=this.group&&this.variant!==be.IconOnly,e=this.variant===be.Compact;return s`
      <a
        class="${$({wrapper:!0,checked:this.checked,"group-selected":this.groupSelected&&this.group,"has-icon":this.hasIcon,[this.variant]:!0})}"
        href=${He(this.href)}
        @click=${this.onClick}
      >
        <div class="visible-wrapper">
          ${this.hasIcon?s`<slot name="icon" class="icon leading"></slot>`:g}
          ${[be.IconOnly,be.IconOnlyLarge].includes(this.variant)?g:s`
                <span
                  part="label"
                  class=${$({label:!0,"label-flyout":a&&!e})}
                >
                  ${this.label}
                </span>
              `}
          ${a?s`
                <div class="flyout-wrapper">
                  <obi-arrow-flyout-google
                    class="icon trailing"
                  ></obi-arrow-flyout-google>
                </div>
              `:g}
          ${this.hasTrailingIcon&&!a?s`<slot name="trailing-icon" class="icon trailing"></slot>`:g}
        </div>
      </a>
    `}};Y.styles=x(Ct);le([n({type:String})],Y.prototype,"label",2);le([n({type:String})],Y.prototype,"href",2);le([n({type:Boolean})],Y.prototype,"checked",2);le([n({type:String})],Y.prototype,"variant",2);le([n({type:Boolean})],Y.prototype,"group",2);le([n({type:Boolean})],Y.prototype,"groupSelected",2);le([n({type:Boolean,reflect:!0})],Y.prototype,"hasIcon",2);le([n({type:Boolean})],Y.prototype,"hasTrailingIcon",2);Y=le([h("obc-navigation-item")],Y);var Oi=Object.defineProperty,zi=Object.getOwnPropertyDescriptor,M=(a,e,t,o)=>{for(var r=o>1?void 0:o?zi(e,t):e,i=a.length-1,l;i>=0;i--)(l=a[i])&&(r=(o?l(e,t,r):l(r))||r);return o&&r&&Oi(e,t,r),r};var E=class extends d{constructor(){super(...arguments),this.size="regular",this.hasSetpoint=!1,this.hasSrc=!1,this.maxDigits=1,this.showZeroPadding=!1,this.fractionDigits=0,this.tag="",this.unit="",this.src="",this.neutralColor=!1,this.horizontal=!1,this.center=!1,this.labelOnly=!1,this.off=!1,this.autoHideSetpoint=!1,this.autoHideDeadband=0}dashedGenerator(){let a=this.showZeroPadding?Math.max(this.maxDigits,1):1;if(this.fractionDigits<1)return"-".repeat(a);{let e=a-this.fractionDigits;return"-".repeat(Math.max(e,1))+"."+"-".repeat(this.fractionDigits)}}render(){let a=this.hasSetpoint&&this.autoHideSetpoint&&this.setpoint!==void 0&&this.value!==void 0&&Math.abs(this.setpoint-this.value)<=this.autoHideDeadband;return s`
      <div
        class=${$({wrapper:!0,[this.size]:!0,"neutral-color":this.neutralColor,off:this.off,horizontal:this.horizontal,center:this.center,"left-aligned":this.labelOnly||this.horizontal&&!this.hasSetpoint,"hide-setpoint":a,"show-zero-padding":this.showZeroPadding})}
      >
        ${this.horizontal&&this.size==="regular"?s`<div class="label">
              <div class="tag" part="tag">${this.tag}</div>
            </div>`:g}
        ${this.hasSetpoint?s`<div class="setpoint">
              <svg
                class="setpoint-arrow"
                width="16"
                height="16"
                viewBox="0 0 16 16"
                fill="none"
                xmlns="http://www.w3.org/2000/svg"
              >
                <path
                  fill="var(--instrument-enhanced-secondary-color)"
                  d="M4.66797 4.80263C4.66797 4.14363 5.45194 3.76746 6.0013 4.16286L10.4456 7.17243C11.0312 7.56899 11.0314 8.43154 10.4459 8.82828L6.0013 11.8401C5.45194 12.2355 4.66797 11.8593 4.66797 11.2003L4.66797 4.80263Z"
                  fill="var(--instrument-enhanced-primary-color)"
                />
              </svg>
              <div class="setpoint-value">${this.setpointValueBlueNumbers}</div>
            </div>`:g}
        ${this.horizontal&&!this.labelOnly&&this.hasSetpoint?s`<div class="divider"></div>`:g}
        ${this.labelOnly?g:s` <div class="value">
              ${this.off?s`<div class="value-blue">
                    <slot name="off-value">OFF</slot>
                  </div>`:s` <div class="value-hint-zero">${this.hintZeros}</div>
                    <div class="value-blue">${this.valueBlueNumbers}</div>`}
            </div>`}
        <div class="label" part="label">
          ${this.horizontal&&this.size==="regular"?g:s`<div class="tag" part="tag">${this.tag}</div>`}
          <div class="unit">${this.unit}</div>
        </div>
        ${this.hasSrc&&this.horizontal?s`<div class="divider src-divider"></div>`:g}
        ${this.hasSrc?s`<div class="src">${this.src}</div>`:g}
      </div>
    `}get setpointValueBlueNumbers(){return this.setpoint===void 0?this.dashedGenerator():this.setpoint.toFixed(this.fractionDigits)}get valueBlueNumbers(){return this.value===void 0?this.dashedGenerator():this.value.toFixed(this.fractionDigits)}get hintZeros(){if(this.value===void 0||this.value<0)return"";let a=this.valueBlueNumbers.length,e=this.maxDigits-a;return e>0?"0".repeat(e):""}};E.styles=x(wt);M([n({type:String})],E.prototype,"size",2);M([n({type:Number})],E.prototype,"setpoint",2);M([n({type:Boolean})],E.prototype,"hasSetpoint",2);M([n({type:Boolean})],E.prototype,"hasSrc",2);M([n({type:Number})],E.prototype,"value",2);M([n({type:Number})],E.prototype,"maxDigits",2);M([n({type:Boolean})],E.prototype,"showZeroPadding",2);M([n({type:Number})],E.prototype,"fractionDigits",2);M([n({type:String})],E.prototype,"tag",2);M([n({type:String})],E.prototype,"unit",2);M([n({type:String})],E.prototype,"src",2);M([n({type:Boolean})],E.prototype,"neutralColor",2);M([n({type:Boolean})],E.prototype,"horizontal",2);M([n({type:Boolean})],E.prototype,"center",2);M([n({type:Boolean})],E.prototype,"labelOnly",2);M([n({type:Boolean})],E.prototype,"off",2);M([n({type:Boolean})],E.prototype,"autoHideSetpoint",2);M([n({type:Number})],E.prototype,"autoHideDeadband",2);E=M([h("obc-instrument-field")],E);var Vi={AUTONOMY:"--roc-mode-autonomy",FALLBACK:"--roc-mode-fallback",SHARED:"--roc-mode-shared",MANUAL:"--roc-mode-manual"},Lt=["#ff3b30","#ffcc00","#34c759","#00c7ff","#ff2daa","#ff9500","#af52de","#00ffb4","#ffffff","#5856d6","#c8ff00","#ff7878","#007aff","#ffd6a5","#a06e3c"];function Hi(a){return Lt[(a-1)%Lt.length]}var _r=class{constructor(e,t){this.canvas=e,this.bevImg=t||null,this.bevUrl=null,this.onDraw=null,this.drawnSt=null,this.ctx=e.getContext("2d"),this.static=null,this.plan=null,this.track=[],this.st=null,this.replayT=null,this.colours={},this.pending=!1,this.draws=0,this.follow=!1;let o=document.getElementById("map-view");o&&o.addEventListener("click",()=>{this.follow=!this.follow,o.textContent=this.follow?"Fit all":"Follow",this.redraw()}),new ResizeObserver(()=>this.resize()).observe(e.parentElement),this.themeChanged()}themeChanged(){let e=getComputedStyle(document.documentElement),t=(o,r)=>e.getPropertyValue(o).trim()||r;this.colours={water:t("--roc-map-water","#cfe3ef"),land:t("--roc-map-land","#c8c3b8"),edge:t("--border-outline-color","#777"),text:t("--element-active-color","#222"),dim:t("--element-neutral-color","#666"),plan:t("--element-active-color","#222"),hazard:t("--alert-alarm-color","#d00"),chosen:t("--roc-chosen","#8e24aa"),vessel:t("--element-active-color","#111"),dock:t("--instrument-enhanced-secondary-color","#1976d2")};for(let[o,r]of Object.entries(Vi))this.colours[o]=t(r,"#888");this.redraw()}resize(){let e=this.canvas.parentElement.getBoundingClientRect(),t=window.devicePixelRatio||1;this.canvas.width=Math.max(50,Math.floor(e.width*t)),this.canvas.height=Math.max(50,Math.floor(e.height*t)),this.canvas.style.width=`${e.width}px`,this.canvas.style.height=`${e.height}px`,this.redraw()}setBev(e,t){if(!this.bevImg){URL.revokeObjectURL(e);return}let o=this.bevUrl;this.bevUrl=e,this.bevImg.onload=()=>{o&&URL.revokeObjectURL(o)},this.bevImg.src=e,this.bevImg.dataset.t=String(t.t),this.bevImg.title=`BEV occupancy at t = ${Number(t.t).toFixed(1)} s (${t.extent_m??"?"} m square, north up, the vessel at the centre; white: free, grey: unknown, black: occupied)`,this.bevImg.hidden=!1}setStatic(e){this.static=e,this.redraw()}setPlan(e){this.plan=e&&e.candidates?e:null,this.redraw()}setTrack(e){this.track=e.slice(),this.redraw()}state(e,t){if(this.st=e,t)this.replayT=e.t;else{let o=this.track[this.track.length-1];!o||e.t<o[0]-1e-6?(o&&e.t<o[0]&&(this.track=[]),this.track.push([e.t,e.x[0],e.x[1],e.mode])):e.t-o[0]>=.2&&this.track.push([e.t,e.x[0],e.x[1],e.mode])}this.redraw()}redraw(){this.pending||(this.pending=!0,requestAnimationFrame(()=>{this.pending=!1,this.draw()}))}bounds(){if(this.follow&&this.st){let[u,v]=this.st.x;return[u-45,u+45,v-45,v+45]}let e=[],t=this.static;if(t){for(let u of t.voyage_plan||[])e.push(u);for(let u of t.hazards||[])e.push(u.position);t.dock&&e.push(t.dock)}for(let u of this.track)e.push([u[1],u[2]]);if(this.st&&e.push(this.st.x),this.plan)for(let u of this.plan.candidates)for(let v of u.path)e.push(v);if(!e.length)return null;let o=1/0,r=-1/0,i=1/0,l=-1/0;for(let u of e)o=Math.min(o,u[0]),r=Math.max(r,u[0]),i=Math.min(i,u[1]),l=Math.max(l,u[1]);return[o-25,r+25,i-25,l+25]}draw(){let{ctx:e,canvas:t}=this,o=t.width,r=t.height,i=this.colours;e.setTransform(1,0,0,1,0,0),e.fillStyle=i.water,e.fillRect(0,0,o,r);let l=this.bounds();if(!l)return;let u=Math.min(o/(l[3]-l[2]),r/(l[1]-l[0])),v=(l[0]+l[1])/2,w=(l[2]+l[3])/2,y=b=>o/2+(b-w)*u,m=b=>r/2-(b-v)*u,f=window.devicePixelRatio||1,B=(b,V,se,Mr)=>{b.length<2||(e.beginPath(),e.setLineDash(Mr||[]),e.strokeStyle=V,e.lineWidth=se*f,b.forEach((me,zt)=>zt?e.lineTo(y(me[1]),m(me[0])):e.moveTo(y(me[1]),m(me[0]))),e.stroke(),e.setLineDash([]))},U=(b,V,se,Mr,me=11)=>{e.font=`${me*f}px "Noto Sans", sans-serif`,e.fillStyle=Mr,e.fillText(b,y(se)+4*f,m(V)-4*f)},D=this.static||{};e.fillStyle=i.land,e.strokeStyle=i.edge,e.lineWidth=f;for(let b of D.quays||[])e.beginPath(),b.forEach((V,se)=>se?e.lineTo(y(V[1]),m(V[0])):e.moveTo(y(V[1]),m(V[0]))),e.closePath(),e.fill(),e.stroke();for(let b of D.piers||[])B([b.start,b.end],i.land,Math.max(2,b.width_m*u/f));for(let b of D.boats||[])this.hull(b.position[0],b.position[1],b.heading,b.length_m,b.beam_m,i.dim,y,m,!0);for(let b of D.buoys||[])e.fillStyle="#f08020",e.beginPath(),e.arc(y(b.position[1]),m(b.position[0]),3*f,0,2*Math.PI),e.fill();for(let b of D.hazards||[])D.avoid_radius_m&&(e.beginPath(),e.setLineDash([4*f,4*f]),e.strokeStyle=i.hazard,e.lineWidth=f,e.arc(y(b.position[1]),m(b.position[0]),D.avoid_radius_m*u,0,2*Math.PI),e.stroke(),e.setLineDash([])),e.fillStyle=i.hazard,e.beginPath(),e.arc(y(b.position[1]),m(b.position[0]),6*f,0,2*Math.PI),e.fill(),U(String(b.kind).toUpperCase(),b.position[0],b.position[1],i.hazard,12);B(D.voyage_plan||[],i.plan,1.5,[8*f,5*f]),D.dock&&(e.strokeStyle=i.dock,e.lineWidth=2*f,e.strokeRect(y(D.dock[1])-6*f,m(D.dock[0])-6*f,12*f,12*f));let S=this.st,oe=S&&S.decided&&S.choice_id!==null&&S.choice_id!==void 0;if(this.plan){for(let b of this.plan.candidates){if(oe&&b.id===S.choice_id)continue;B(b.path,oe?i.dim:Hi(b.id),oe?.8:1.4);let se=b.path[b.path.length-1];U(String(b.id),se[0],se[1],oe?i.dim:i.text,10)}if(oe&&S.choice_id>0){let b=this.plan.candidates.find(V=>V.id===S.choice_id);if(b){B(b.path,i.chosen,4);let V=b.path[b.path.length-1];U(`${b.id} chosen`,V[0],V[1],i.chosen,12)}}if(this.plan.station_point){let b=this.plan.station_point;e.fillStyle=oe&&S.choice_id===0?i.chosen:i.dim,e.fillRect(y(b[1])-3*f,m(b[0])-3*f,6*f,6*f),oe&&S.choice_id===0&&U("0 keep station",b[0],b[1],i.chosen,12)}}let q=this.replayT===null?this.track:this.track.filter(b=>b[0]<=this.replayT+1e-6);e.lineWidth=2.5*f,e.lineJoin="round";for(let b=1;b<q.length;){let V=q[b][3];for(e.beginPath(),e.strokeStyle=i[V]||i.dim,e.moveTo(y(q[b-1][2]),m(q[b-1][1]));b<q.length&&q[b][3]===V;)e.lineTo(y(q[b][2]),m(q[b][1])),b++;e.stroke()}if(e.lineJoin="miter",S){let b=D.vessel||{length_m:8.45,beam_m:2.8};this.hull(S.x[0],S.x[1],S.x[2],b.length_m,b.beam_m,i[S.mode]||i.vessel,y,m,!0,i.vessel)}let Le=Math.pow(10,Math.floor(Math.log10(120*f/u))),eo=[1,2,5].map(b=>b*Le).filter(b=>b*u<=160*f).pop()||Le;e.fillStyle=i.text,e.fillRect(10*f,r-14*f,eo*u,3*f),e.font=`${11*f}px "Noto Sans", sans-serif`,e.fillText(`${eo} m`,10*f,r-20*f),e.fillText("N \u2191",o-34*f,18*f),this.draws++,S&&S!==this.drawnSt&&(this.drawnSt=S,this.onDraw&&this.onDraw())}hull(e,t,o,r,i,l,u,v,w,y){let{ctx:m}=this,f=[[r/2,0],[.3*r,i/2],[-r/2,i/2],[-r/2,-i/2],[.3*r,-i/2]],B=Math.cos(o),U=Math.sin(o);m.beginPath(),f.forEach(([D,S],oe)=>{let q=e+B*D-U*S,Le=t+U*D+B*S;oe?m.lineTo(u(Le),v(q)):m.moveTo(u(Le),v(q))}),m.closePath(),m.fillStyle=l,w&&m.fill(),y&&(m.strokeStyle=y,m.lineWidth=1.5*(window.devicePixelRatio||1),m.stroke())}};var _t={KeyW:[0,1],ArrowUp:[0,1],KeyS:[0,-1],ArrowDown:[0,-1],KeyD:[1,1],ArrowRight:[1,1],KeyA:[1,-1],ArrowLeft:[1,-1],KeyE:[2,1],KeyQ:[2,-1]},Ai=.5,Pi=40,Zi=.08;function De(a){return Math.max(-1,Math.min(1,a))}var $r=class{constructor(e,t,o){this.roc=e,this.pad=t,this.yawStrip=o,this.enabled=!1,this.seq=0,this.down=new Map,this.pointer=null,this.pointerYaw=null,this.lastSent=null,this.source="none",this.knob=t.querySelector(".knob"),this.yawKnob=o.querySelector(".knob"),window.addEventListener("keydown",r=>this.key(r,!0)),window.addEventListener("keyup",r=>this.key(r,!1)),window.addEventListener("blur",()=>{this.down.clear(),this.send(null)}),this.dragPad(t,(r,i)=>{this.pointer=[-i,r]},()=>{this.pointer=null}),this.dragPad(o,r=>{this.pointerYaw=r},()=>{this.pointerYaw=null}),setInterval(()=>this.tick(),Pi)}setEnabled(e){this.enabled=e,document.body.classList.toggle("at-helm",e),e||(this.down.clear(),this.pointer=null,this.pointerYaw=null,this.draw([0,0,0]))}key(e,t){if(!(!_t[e.code]||e.target.closest?.("input,textarea,select"))){if(!this.enabled){t&&!e.repeat&&this.roc.notice?.("take the helm to command");return}if(e.preventDefault(),t){if(e.repeat&&this.down.has(e.code))return;this.down.set(e.code,e.shiftKey)}else this.down.delete(e.code);this.send(performance.timeOrigin+e.timeStamp)}}dragPad(e,t,o){let r=l=>{let u=e.getBoundingClientRect(),v=De((l.clientX-u.left)/u.width*2-1),w=De((l.clientY-u.top)/u.height*2-1);return[v,w]};e.addEventListener("pointerdown",l=>{this.enabled&&(e.setPointerCapture(l.pointerId),t(...r(l)),this.send(performance.timeOrigin+l.timeStamp))}),e.addEventListener("pointermove",l=>{!this.enabled||!e.hasPointerCapture(l.pointerId)||t(...r(l))});let i=l=>{e.hasPointerCapture?.(l.pointerId)&&e.releasePointerCapture(l.pointerId),o(),this.send(performance.timeOrigin+l.timeStamp)};e.addEventListener("pointerup",i),e.addEventListener("pointercancel",i)}gamepad(){let e=navigator.getGamepads?navigator.getGamepads():[];for(let t of e){if(!t||!t.connected)continue;let o=i=>Math.abs(t.axes[i]||0)>Zi?t.axes[i]:0,r=[-o(1),o(0),o(2)];if(r.some(i=>i!==0))return r}return null}value(){let e=this.gamepad();if(e)return[e.map(De),"gamepad"];if(this.pointer||this.pointerYaw!==null){let o=this.pointer||[0,0];return[[o[0],o[1],this.pointerYaw??0].map(De),"pointer"]}let t=[0,0,0];for(let[o,r]of this.down){let[i,l]=_t[o];t[i]+=l*(r?1:Ai)}return[t.map(De),this.down.size?"keyboard":"none"]}draw(e){this.knob.style.transform=`translate(${e[1]*50}%, ${-e[0]*50}%)`,this.yawKnob.style.transform=`translateX(${e[2]*50}%)`;let t=document.getElementById("stick-value");t&&(t.textContent=`surge ${e[0].toFixed(2)}  sway ${e[1].toFixed(2)}  yaw ${e[2].toFixed(2)}`)}send(e){if(!this.enabled)return;let[t,o]=this.value();this.draw(t);let r={type:"input",seq:this.seq++,surge:t[0],sway:t[1],yaw:t[2],src:o};e&&(r.tc=e),this.roc.send(r),this.lastSent=t}tick(){this.enabled&&this.send(null)}};var $t={alarm:"alarm",warning:"warning",caution:"caution"};function J(a,e=2){return a==null||Number.isNaN(a)?"-":Number(a).toFixed(e)}function L(a){return document.getElementById(a)}function Di(a){return String(a??"").replace(/[&<>"]/g,e=>({"&":"&amp;","<":"&lt;",">":"&gt;",'"':"&quot;"})[e])}var Er=class{constructor(e){this.roc=e,this.decision=null,this.staticInfo=null,this.noticeTimer=null,e.notice=t=>this.notice(t,"info")}bind(e){this.actions=e,L("take-helm").addEventListener("click",()=>this.roc.atHelm?e.releaseHelm():e.takeHelm()),L("raise-alert").addEventListener("click",()=>{if(!this.roc.atHelm){this.notice("take the helm to raise the alert","info");return}e.raiseAlert(!(this.roc.state&&this.roc.state.manual_alert))}),L("pause").addEventListener("click",()=>this.roc.state&&this.roc.state.paused?e.resume():e.pause()),L("step").addEventListener("click",()=>e.step());let t=L("theme"),o=localStorage.getItem("roc-theme");o&&this.setTheme(o),t.addEventListener("value",r=>this.setTheme(r.detail?.value??t.value));for(let r of t.querySelectorAll("obc-toggle-button-option"))r.addEventListener("click",()=>this.setTheme(r.value))}setTheme(e){if(!["day","dusk","night","bright"].includes(e))return;document.documentElement.dataset.obcTheme=e,localStorage.setItem("roc-theme",e);let t=L("theme");t.value!==e&&(t.value=e),this.actions?.theme(e)}setStatic(e,t){this.staticInfo=e;let o=L("topbar");o.pageName=`${e.scenario}${t==="replay"?" (replay)":""}`;let r=e.selector||{};L("selector-name").textContent=r.name||"unknown",L("selector-detail").textContent=r.detail||"",L("selector-name").dataset.kind=r.kind||"",document.body.classList.toggle("replay",t==="replay")}connection(e){L("connection").textContent=e,L("connection").dataset.status=e.startsWith("connected")?"ok":"down"}put(e,t,o){let r=e+"."+t;if(this.shown[r]===o)return;this.shown[r]=o;let i=L(e);t==="text"?i.textContent=o:t.startsWith("data-")?i.dataset[t.slice(5)]=o:t==="width"?i.style.width=o:i[t]=o}state(e){this.shown||(this.shown={});let t=e.mode;this.put("mode","text",t),document.body.dataset.rocMode!==t&&(document.body.dataset.rocMode=t);let o=e.joystick_active?e.human_weight:0;this.put("operator-weight","text",J(o)),this.put("autonomy-weight","text",J(e.autonomy_weight)),this.put("alpha","text",J(e.alpha)),this.put("alpha-bar","width",`${Math.round(100*e.alpha)}%`),this.put("order","text",e.order_text),this.put("sim-time","text",`t ${J(e.t,1)} / ${J(e.duration_s,0)} s`);let r=Math.hypot(e.x[3],e.x[4])/.514444;this.put("sog","value",Math.round(r*10)/10),this.put("hdg","value",Math.round((e.x[2]*180/Math.PI%360+360)%360*2)/2);let i=e.replay?"replay":e.finished?"run ended":e.paused?"PAUSED":`x${J(e.speed,1)}`;if(this.put("run-state","text",i),this.put("pause","text",e.paused?"Resume":"Pause"),this.put("step","disabled",!e.paused),this.put("gate","text",e.gate),this.put("viewers","text",e.viewers===void 0?"":`${e.viewers} viewer${e.viewers===1?"":"s"}`),this.put("raise-alert","text",e.manual_alert?"Clear hand alert":"Raise alert"),e.t_decision!==null&&e.t_decision!==void 0&&!e.decided){let l=Math.max(0,e.t_decision-e.t);this.put("countdown","text",`decision in ${l.toFixed(1)} s`),this.put("countdown","data-state","pending")}else e.decided?(this.put("countdown","text","decided"),this.put("countdown","data-state","decided")):(this.put("countdown","text","no alert"),this.put("countdown","data-state","idle"));e.replay&&this.showDecisionAt(e.t)}helm(e){let t=L("helm-status"),o=L("take-helm");if(!e){t.textContent="not connected",o.textContent="Take helm";return}e.yours?t.textContent="YOU HAVE THE HELM":e.holder!==null?t.textContent=`viewer ${e.holder} has the helm`:t.textContent="nobody at the helm",t.dataset.yours=e.yours?"yes":"no",o.textContent=e.yours?"Release helm":"Take helm",e.reason&&e.reason.startsWith("refused")&&this.notice(e.reason,"warning")}notice(e,t="info"){let o=L("notice");o.textContent=e,o.dataset.level=t,o.hidden=!1,clearTimeout(this.noticeTimer),this.noticeTimer=setTimeout(()=>{o.hidden=!0},4e3)}selectorView(e,t){let o=L("selector-view");o.src=e,o.hidden=!1,o.title=`the frame the selector was given at t = ${J(t.t,1)} s (K = ${t.K??"?"})`}setEvents(e){L("events").innerHTML="",this.decision=null,this.allEvents=e.slice(),this.addEvents(e,!0)}addEvents(e,t=!1){t||(this.allEvents=(this.allEvents||[]).concat(e));let o=L("events");for(let r of e){let i=document.createElement("li");i.dataset.event=r.event,i.dataset.t=r.t,i.textContent=`${J(r.t,2)} s  ${r.event.replaceAll("_"," ")}`+(r.cause?` (${r.cause})`:""),o.prepend(i),r.event==="decision"&&!this.roc.hello?.mode?.startsWith("replay")&&this.showDecision(r)}for(;o.children.length>200;)o.lastChild.remove();this.roc.mode==="replay"&&this.roc.state&&this.filterEvents(this.roc.state.t)}filterEvents(e){for(let t of L("events").children)t.hidden=Number(t.dataset.t)>e+1e-6}showDecisionAt(e){let t=(this.allEvents||[]).filter(o=>o.event==="decision"&&o.t<=e+1e-6).pop();t!==this.decision&&(t?this.showDecision(t):(this.decision=null,L("decision").textContent="no decision yet",L("rationale").innerHTML="")),this.filterEvents(e)}showDecision(e){this.decision=e;let t=e.choice_id===0?"keep station (0)":`path ${e.choice_id}`;L("decision").textContent=`${t} by ${e.selector}, latency ${J(e.latency_s,1)} s`+(e.fallback_reason?` (fallback: ${e.fallback_reason})`:""),L("decision").dataset.choice=String(e.choice_id);let o=[["see",e.see],["implications",e.implications],["action",e.action],["confidence",e.confidence===null||e.confidence===void 0?null:J(e.confidence,2)]];L("rationale").innerHTML=o.filter(([,r])=>r!=null&&r!=="").map(([r,i])=>`<dt>${r}</dt><dd>${Di(i)}</dd>`).join("")||"<dt>rationale</dt><dd>this selector gives none (an offline selector decides by rule)</dd>"}setAlarms(e){let t=L("alarms");t.innerHTML="";let o=0,r=null,i={alarm:3,warning:2,caution:1};for(let u of[...e].reverse()){let v=document.createElement("obc-alert-menu-item");v.title=u.title,v.description=u.text,v.time=`${J(u.t,1)} s`,v.status=u.acked?"acknowledged":"unacknowledged",v.size="double-line",v.dataset.id=u.id,v.dataset.acked=u.acked?"yes":"no",v.dataset.severity=u.severity;let w=document.createElement("obc-alert-icon");w.slot="alert-icon",w.type=$t[u.severity]||"caution",w.active=!0,w.acknowledged=u.acked,v.appendChild(w),v.addEventListener("ack-click",()=>{if(!this.roc.atHelm){this.notice("take the helm to acknowledge","info");return}this.actions.ack(u.id)}),t.appendChild(v),u.acked||(o++,(!r||i[u.severity]>i[r])&&(r=u.severity))}let l=L("alert-count");l.nAlerts=o,l.counter=!0,l.alertType=r?$t[r]:void 0,l.blinking=r==="alarm",L("alarm-summary").textContent=o?`${o} unacknowledged`:"all acknowledged"}};var Sr=class{constructor(e){this.roc=e,this.slider=document.getElementById("replay-slider"),this.label=document.getElementById("replay-time"),this.playBtn=document.getElementById("replay-play"),this.speedSel=document.getElementById("replay-speed"),this.t=0,this.tEnd=0,this.playing=!1,this.lastSeek=0,this.slider.addEventListener("input",()=>this.seek(Number(this.slider.value),!0)),this.playBtn.addEventListener("click",()=>this.toggle())}setup(e){document.getElementById("replay-bar").hidden=!1;let t=e.static;this.tEnd=t.duration_s,this.slider.min=0,this.slider.max=String(this.tEnd),this.slider.step=String(t.dt_s||.05);let o=document.getElementById("replay-ticks");o.innerHTML="";for(let r of e.frames||[]){let i=document.createElement("option");i.value=String(r.t),o.appendChild(i)}}seek(e,t=!1){this.t=Math.max(0,Math.min(this.tEnd,e)),t||(this.slider.value=String(this.t)),this.roc.send({type:"seek",t:this.t}),this.lastSeek=performance.now()}showState(e){this.label.textContent=`${e.t.toFixed(2)} / ${this.tEnd.toFixed(1)} s`}toggle(){if(this.playing=!this.playing,this.playBtn.textContent=this.playing?"Pause":"Play",this.playing){let e=performance.now(),t=()=>{if(!this.playing)return;let o=performance.now(),r=Number(this.speedSel.value)||1;this.t+=(o-e)/1e3*r,e=o,this.t>=this.tEnd&&(this.t=this.tEnd,this.toggle()),o-this.lastSeek>=50&&this.seek(this.t),requestAnimationFrame(t)};requestAnimationFrame(t)}}};var Ti=new URLSearchParams(location.search),Jr=Ti.get("token"),Bt=sessionStorage.getItem("roc-client")||(()=>{let a="page-"+Math.random().toString(36).slice(2,10);return sessionStorage.setItem("roc-client",a),a})(),X={stateLatencyMs:[],eventLatencyMs:[],stateRecvMs:[],eventRecvMs:[],frameTimes:[],mapTimes:[],bevTimes:[],statesReceived:0,framesReceived:0,reconnects:0},C={clientId:Bt,token:Jr,metrics:X,ws:null,connected:!1,hello:null,state:null,helm:null,you:null,events:[],alarms:[],plan:null,mode:"live",send(a){return this.ws&&this.ws.readyState===WebSocket.OPEN?(this.ws.send(JSON.stringify(a)),!0):!1},get atHelm(){return this.helm!==null&&this.helm.yours===!0}};window.__roc=C;function ge(a,e,t=2e3){a.push(e),a.length>t&&a.splice(0,a.length-t)}function Et(a){requestAnimationFrame(()=>setTimeout(a,0))}var Z,ne,Qr,Xr,Br=null,Kr=null;function Ii(a){let t=new DataView(a).getUint32(0),o=JSON.parse(new TextDecoder().decode(new Uint8Array(a,4,t))),r=new Uint8Array(a,4+t),i=new Blob([r],{type:o.mime||"image/jpeg"}),l=URL.createObjectURL(i);if(o.kind==="bev"){ge(X.bevTimes,performance.now()),ne.setBev(l,o);return}if(o.kind==="selector_view"){Kr&&URL.revokeObjectURL(Kr),Kr=l,Z.selectorView(l,o);return}X.framesReceived++,Mt({url:l,header:o,bytes:r})}var Yr=null,ke=null;function Mt(a){if(Yr){ke&&URL.revokeObjectURL(ke.url),ke=a;return}Yr=a;let e=document.getElementById("camera"),t=()=>{if(Br&&Br!==a.url&&URL.revokeObjectURL(Br),Br=a.url,ge(X.frameTimes,performance.now()),Yr=null,ke){let i=ke;ke=null,Mt(i)}};e.onload=t,e.onerror=t;let o=a.header;e.dataset.seq=String(o.seq),e.dataset.t=String(o.t),e.dataset.file=o.file||"",e.src=a.url,document.getElementById("camera-meta").textContent=`camera t = ${o.t.toFixed(1)} s`+(o.file?`  (${o.file})`:"");let r=a.bytes;C.mode==="replay"&&crypto.subtle&&crypto.subtle.digest("SHA-256",r).then(i=>{e.dataset.sha256=[...new Uint8Array(i)].map(l=>l.toString(16).padStart(2,"0")).join("")})}function ji(a){switch(a.type){case"hello":C.hello=a,C.mode=a.mode,C.you=a.you,C.events=a.events||[],C.alarms=a.alarms||[],C.plan=a.plan,document.body.dataset.mode=a.mode,ne.setStatic(a.static),ne.setPlan(a.plan),ne.setTrack(a.track||[]),Z.setStatic(a.static,a.mode),Z.setEvents(C.events),Z.setAlarms(C.alarms),a.mode==="replay"&&Xr.setup(a);break;case"state":{X.statesReceived++,C.state=a,Z.state(a),a.tw&&ge(X.stateRecvMs,Date.now()-a.tw),ne.state(a,C.mode==="replay"),a.tw&&Et(()=>ge(X.stateLatencyMs,Date.now()-a.tw)),C.mode==="replay"&&Xr.showState(a);break}case"events":a.tw&&ge(X.eventRecvMs,Date.now()-a.tw);for(let e of a.events)C.events.push(e);Z.addEvents(a.events),a.tw&&Et(()=>ge(X.eventLatencyMs,Date.now()-a.tw));break;case"alarms":C.alarms=a.alarms,Z.setAlarms(a.alarms);break;case"plan":C.plan=a,ne.setPlan(a);break;case"helm":C.helm=a,Z.helm(a),Qr.setEnabled(a.yours===!0);break;case"notice":Z.notice(a.text,a.level);break;case"pong":break;default:break}}var Te=500;function Ot(){let a=location.protocol==="https:"?"wss":"ws",e=Jr?`?token=${encodeURIComponent(Jr)}`:"",t=new WebSocket(`${a}://${location.host}/ws${e}`);t.binaryType="arraybuffer",C.ws=t,Z.connection("connecting"),t.onopen=()=>{C.connected=!0,Te=500,Z.connection("connected"),C.send({type:"hello",client:Bt})},t.onmessage=o=>{typeof o.data=="string"?ji(JSON.parse(o.data)):Ii(o.data)},t.onclose=o=>{if(C.connected=!1,C.helm=null,Qr.setEnabled(!1),Z.helm(null),o.code===4401||o.code===4403){Z.connection(`refused: ${o.reason||o.code}`);return}X.reconnects++,Z.connection(`reconnecting in ${(Te/1e3).toFixed(1)} s`),setTimeout(Ot,Te),Te=Math.min(5e3,Te*2)}}function St(){ne=new _r(document.getElementById("map"),document.getElementById("bev")),ne.onDraw=()=>ge(X.mapTimes,performance.now()),Z=new Er(C),Qr=new $r(C,document.getElementById("pad"),document.getElementById("yaw")),Xr=new Sr(C),Z.bind({takeHelm:()=>C.send({type:"take_helm"}),releaseHelm:()=>C.send({type:"release_helm"}),raiseAlert:a=>C.send({type:"alert",raise:a}),ack:a=>C.send({type:"ack",id:a}),pause:()=>C.send({type:"pause"}),resume:()=>C.send({type:"resume"}),step:()=>C.send({type:"step",n:1}),theme:a=>ne.themeChanged(a)}),Ot(),setInterval(()=>C.send({type:"ping",tc:Date.now()}),5e3)}document.readyState==="loading"?document.addEventListener("DOMContentLoaded",St):St();
